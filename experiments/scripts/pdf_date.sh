#!/usr/bin/env bash
# pdf_date.sh PDF: sets the PDF's creation date to SOURCE_DATE_EPOCH (default 0), in
# place and at the same length, so the file is the same on every run: cairo 1.16
# (Debian 12) ignores SOURCE_DATE_EPOCH.
set -eu
d=$(date -u -d "@${SOURCE_DATE_EPOCH:-0}" +%Y%m%d%H%M%S)
perl -pi -e "s{/CreationDate \\(D:\\d{14}Z\\)}{/CreationDate (D:${d}Z)}g" "$1"
