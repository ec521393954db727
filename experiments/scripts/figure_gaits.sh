# Which gaits the figures, the report and the tolerance bands use. Sourced (bash) by
# experiments/scripts/figures.sh, paper/build.sh and tests/test_bands.sh, so that all three
# agree, and by experiments/scripts/gaits.sh for the speeds it searches. Reads GAIT_DIR,
# SPEEDS, FIG_GAIT and DISTURB_GAIT when set; sets:
#
#   GAIT_DIR       when unset: experiments/gaits/soft-neck, the gait table with the stance
#                  neck spring at half the paper's value, the only fixed set we found that
#                  gallops cleanly at all nine of the paper's speeds (docs/search.md). The
#                  paper-valued table, experiments/gaits, lacks 7.8 m/s; GAIT_DIR=
#                  experiments/gaits draws every figure from it instead.
#   PAPER_SPEEDS   the paper's nine speeds (m/s), the goal of the gait table
#   TABLE_SPEEDS   the gait table's speeds: the paper's and 7.6 m/s, the step of the
#                  search's chain to 7.8 m/s (experiments/scripts/gaits.sh)
#   SPEEDS         when unset: those of TABLE_SPEEDS whose gallop-U.ini is in GAIT_DIR
#   MISSING_SPEEDS those of PAPER_SPEEDS with no gait file (empty when SPEEDS was given)
#   FIG_GAIT       when unset: gallop-6.8 (the paper's speed for Figs. 2-6), or, if the
#                  table has no 6.8 m/s gait, the fastest gait of SPEEDS below 6.8 m/s
#   DISTURB_GAIT   when unset: chosen as FIG_GAIT (Fig. 7 is at 6.8 m/s in the paper)
#   GAIT_NOTE      a sentence naming every substitution, empty when there is none

PAPER_SPEEDS="5.0 5.2 5.6 6.0 6.4 6.8 7.2 7.4 7.8"
TABLE_SPEEDS="5.0 5.2 5.6 6.0 6.4 6.8 7.2 7.4 7.6 7.8"
GAIT_DIR=${GAIT_DIR:-experiments/gaits/soft-neck}
MISSING_SPEEDS=""
if [ -z "${SPEEDS:-}" ]; then
    SPEEDS=""
    for _u in $TABLE_SPEEDS; do
        if [ -f "$GAIT_DIR/gallop-$_u.ini" ]; then
            SPEEDS="${SPEEDS:+$SPEEDS }$_u"
        else
            case " $PAPER_SPEEDS " in
            *" $_u "*) MISSING_SPEEDS="${MISSING_SPEEDS:+$MISSING_SPEEDS }$_u" ;;
            esac
        fi
    done
fi

# The stem of the paper's gait at 6.8 m/s, or of the fastest speed of SPEEDS below it.
_paper_gait() {
    local u best=""
    for u in $SPEEDS; do
        [ -f "$GAIT_DIR/gallop-$u.ini" ] || continue
        if awk -v u="$u" 'BEGIN { exit !(u <= 6.8) }'; then
            if [ -z "$best" ] || awk -v u="$u" -v b="$best" 'BEGIN { exit !(u > b) }'; then
                best=$u
            fi
        fi
    done
    echo "gallop-${best:-6.8}"
}
GAIT_NOTE=""
[ -z "$MISSING_SPEEDS" ] ||
    GAIT_NOTE="The gait table has no gait at ${MISSING_SPEEDS// /, } m/s."
_pg=$(_paper_gait)
if [ -z "${FIG_GAIT:-}" ]; then
    FIG_GAIT=$_pg
    [ "$FIG_GAIT" = gallop-6.8 ] ||
        GAIT_NOTE="${GAIT_NOTE:+$GAIT_NOTE }Figs. 2-6 use $FIG_GAIT in place of the paper's 6.8 m/s."
fi
if [ -z "${DISTURB_GAIT:-}" ]; then
    DISTURB_GAIT=$_pg
    [ "$DISTURB_GAIT" = gallop-6.8 ] ||
        GAIT_NOTE="${GAIT_NOTE:+$GAIT_NOTE }Fig. 7 uses $DISTURB_GAIT in place of the paper's 6.8 m/s."
fi
unset _u _pg
