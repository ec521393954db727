#!/usr/bin/env bash
# Outputs never destroy a file (experiments/lib/out_file.h): an output that names
# an input is refused; devices, FIFOs and standard output are written in place;
# a symlink keeps being a link; a failed write exits 1, names the path and
# leaves no file; an interrupt leaves no temporary file. Also gait files saved
# on Windows (CRLF line ends, a UTF-8 BOM).
# usage: tests/test_outputs.sh PATH/TO/horse
# Ends with a line "N passed, M failed"; exit status 0 only if M is 0.
set -u

horse=${1:?usage: test_outputs.sh PATH/TO/horse}
horse=$(cd "$(dirname "$horse")" && pwd)/$(basename "$horse")   # the test cds
here=$(cd "$(dirname "$0")" && pwd)
example="$here/../experiments/gaits/example-5.2.ini"
# A gait that gallops for the whole run: the example falls within a second of
# wall time, before an interrupt sent to it would arrive.
galloping="$here/../experiments/gaits/soft-neck/gallop-6.8.ini"
work=$(mktemp -d "${TMPDIR:-/tmp}/test_outputs.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1

. "$here/lib.sh"

# run STATUS DESCRIPTION -- ARGS...: expect exit STATUS; stdout/stderr in out, err
run_out=out run_err=err
run() { local want=$1 what=$2; shift 3; run_horse "$want" "$what" "$@"; }
no_temp_files() { # DIR DESCRIPTION
    if ls "$1" | grep -q '\.tmp\.'; then fail "$2: temporary file left in $1"; else pass; fi
}
rows() { wc -l <"$1" | tr -d ' '; }

cp "$example" gait.ini
cp gait.ini gait.orig
sim=(simulate gait.ini --time 0.05 --quiet)

# --- an output that is an input of the run is refused, the input kept
run 2 "--out the gait file" -- "${sim[@]}" --out gait.ini
contains err "gait.ini" "refusal names the file"
contains err "input" "refusal says why"
check "the gait file is unchanged" cmp -s gait.ini gait.orig
ln -s gait.ini gait-link.ini
run 2 "--out a symlink to the gait file" -- "${sim[@]}" --out gait-link.ini
ln gait.ini gait-hard.ini
run 2 "--out a hard link of the gait file" -- "${sim[@]}" --out gait-hard.ini
check "the gait file is unchanged after the links" cmp -s gait.ini gait.orig
check "the symlink is still a symlink" test -L gait-link.ini
no_temp_files . "refused outputs"
run 2 "cut --out a gait" -- cut gait.ini --out gait.ini
run 2 "sweep --out a gait" -- sweep gait.ini --out gait.ini
run 2 "regress --write a gait" -- regress --write gait.ini gait.ini
run 2 "orbit --write-start the gait" -- orbit gait.ini --write-start gait.ini
run 2 "search --out its --base" -- search --speed 5.2 --base gait.ini --out gait.ini \
    --generations 1 --population 4
check "the gait file is unchanged after every refusal" cmp -s gait.ini gait.orig
run 2 "--out a directory" -- "${sim[@]}" --out .
contains err "directory" "a directory output says so"

# --- a regular file: replaced whole, keeps its permissions
run 0 "--out a new file" -- "${sim[@]}" --out run.csv
want_rows=$(rows run.csv)
check "the CSV has a header and rows" test "$want_rows" -gt 10
echo old >run.csv
chmod 640 run.csv
run 0 "--out an existing file" -- "${sim[@]}" --out run.csv
check "the existing file is replaced" test "$(rows run.csv)" -eq "$want_rows"
check "the replaced file keeps its mode" test "$(stat -c %a run.csv)" = 640
no_temp_files . "regular outputs"

# --- a symlink to a regular file: the target is written, the link stays
echo old >target.csv
ln -s target.csv link.csv
run 0 "--out a symlink to a file" -- "${sim[@]}" --out link.csv
check "the link is still a link" test -L link.csv
check "the link's target holds the CSV" test "$(rows target.csv)" -eq "$want_rows"
mkdir sub
ln -s ../target2.csv sub/rel-link.csv
run 0 "--out a relative symlink to a missing file" -- "${sim[@]}" --out sub/rel-link.csv
check "the relative link is still a link" test -L sub/rel-link.csv
check "the missing target is created" test "$(rows target2.csv)" -eq "$want_rows"
no_temp_files . "symlink outputs"
no_temp_files sub "symlink outputs"

# --- "-" and names of standard output
run 0 "--out -" -- simulate gait.ini --time 0.05 --out -
check "--out - writes the CSV to stdout" test "$(rows out)" -eq "$want_rows"
contains err "status:" "--out -: the summary goes to stderr"
check "--out - creates no file named -" test ! -e ./-
run 0 "--out /dev/stdout" -- simulate gait.ini --time 0.05 --out /dev/stdout
check "--out /dev/stdout writes the CSV to stdout" test "$(rows out)" -eq "$want_rows"
check "--out /dev/stdout: stdout is still the file the shell made" test -f out
"$horse" "${sim[@]}" --out /dev/stdout | cat >piped.csv
check "--out /dev/stdout into a pipe" test "$(rows piped.csv)" -eq "$want_rows"

# --- devices and FIFOs are written in place, never replaced
run 0 "--out /dev/null" -- "${sim[@]}" --out /dev/null
check "/dev/null is still a character device" test -c /dev/null
if [ -e /dev/full ]; then
    run 1 "--out /dev/full" -- "${sim[@]}" --out /dev/full
    contains err "/dev/full" "the failed write names the path"
    contains err "No space left" "the failed write says why"
    check "/dev/full is still a character device" test -c /dev/full
    check "no temporary file beside /dev/full" test -z "$(ls /dev | grep '^full\.tmp')"
    ln -s /dev/full full-link
    run 1 "--out a symlink to /dev/full" -- "${sim[@]}" --out full-link
    check "the link to /dev/full is still a link" test -L full-link
    run 1 "--out /dev/full, a long run" -- simulate gait.ini --time 1 --out /dev/full
    contains out "status:          failed" "a failed CSV is not reported completed"
    run 1 "search --out /dev/full" -- search --speed 5.2 --base gait.ini --out /dev/full \
        --generations 1 --population 4 --eval-time 0.3 --quiet
    contains err "/dev/full" "search names the path it could not write"
fi
mkfifo fifo
cat fifo >from-fifo &
reader=$!
run 0 "--out a FIFO" -- "${sim[@]}" --out fifo
# If horse never opened the FIFO, the reader still waits for a writer.
kill -0 "$reader" 2>/dev/null && timeout 5 bash -c ': >fifo'
wait "$reader"
check "the FIFO is still a FIFO" test -p fifo
check "the FIFO's reader got the CSV" test "$(rows from-fifo)" -eq "$want_rows"
no_temp_files . "device and FIFO outputs"

# --- an interrupt leaves no temporary file and the old output as it was
echo old >kept.csv
"$horse" simulate "$galloping" --time 60 --quiet --out kept.csv &
pid=$!
for _ in $(seq 50); do
    ls | grep -q '^kept\.csv\.tmp\.' && break
    sleep 0.1
done
sleep 0.5
check "the run is still going when interrupted" kill -INT "$pid"
wait "$pid"
check "SIGINT exits 130" test $? -eq 130
check "SIGINT leaves the old output" test "$(cat kept.csv)" = old
no_temp_files . "SIGINT"

# --- an output in a missing folder is an error naming the folder (as for cp), and
# makes no folder; a command's own output folder (--out DIR) is made
run 2 "--out into a missing folder" -- simulate "$example" --time 0.1 --out no/such/dir/o.csv
contains err "no folder no/such/dir" "the missing folder is named"
check "no folder is left behind" test ! -e no
run 2 "--out under a file" -- simulate "$example" --time 0.1 --out out/o.csv
contains err "out is not a folder" "a file in the way is named"
run 0 "horse sequence makes its own --out folder" -- sequence "$galloping" --transient 1 --time 3 --out made/by/sequence
check "the output folder was made" test -s made/by/sequence/sequence.csv

# --- gait files saved on Windows: CRLF line ends and a UTF-8 BOM
run 0 "the LF gait" -- "${sim[@]}" --out lf.csv
{ printf '\357\273\277'; sed 's/$/\r/' gait.ini; } >windows.ini
run 0 "a CRLF gait file with a BOM" -- simulate windows.ini --time 0.05 --quiet --out crlf.csv
check "the CRLF gait runs like the LF one" cmp -s <(tail -n +2 lf.csv) <(tail -n +2 crlf.csv)
run 0 "params of the Windows gait" -- simulate windows.ini --time 0.01 --quiet
{ printf '\357\273\277'; sed -e 's/^speed *=.*/speed = fast/' -e 's/$/\r/' gait.ini; } >bad-win.ini
line=$(grep -n '^speed' gait.ini | cut -d: -f1)
run 2 "a bad value in a CRLF gait file" -- simulate bad-win.ini --time 0.01 --quiet
contains err "bad-win.ini:$line:" "the message names the file and line"
check "the message holds no carriage return" test -z "$(tr -cd '\r' <err)"

if command -v iconv >/dev/null; then
    iconv -f UTF-8 -t UTF-16 gait.ini >utf16.ini
    run 2 "a UTF-16 gait file" -- simulate utf16.ini --time 0.01 --quiet
    contains err "utf16.ini:1: the file is UTF-16" "UTF-16 is named, with file and line"
fi

report
