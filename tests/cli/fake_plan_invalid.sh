#!/bin/sh
# hbf bench test stand-in for `hbf plan`: plans with the real one ($HBF_REAL), then corrupts the
# plan it wrote (an effect's value the domain does not have): bench must re-validate and refuse it.
"$HBF_REAL" "$@"
code=$?
out=""
prev=""
for a in "$@"; do
  [ "$prev" = "--out" ] && out="$a"
  prev="$a"
done
sed -i '0,/"value": "/s//"value": "zz/' "$out"
exit $code
