#!/usr/bin/env bash
# The urdfdom column of tests/data/urdf_corpus/VERDICTS.tsv is what check_urdf (Debian's
# liburdfdom-tools) says today: each file it accepts is recorded "accepted", each it refuses
# "refused" — so the corpus test's "every file urdfdom accepts loads" rests on urdfdom itself.
set -euo pipefail
corpus=$1
command -v check_urdf >/dev/null || { echo "check_urdf not installed (tools/install-deps installs liburdfdom-tools)" >&2; exit 1; }
fail=0 n=0
while IFS=$'\t' read -r file urdfdom _; do
  [[ -z "$file" || "$file" == \#* ]] && continue
  n=$((n + 1))
  if check_urdf "$corpus/$file" >/dev/null 2>&1; then actual=accepted; else actual=refused; fi
  if [[ "$actual" != "$urdfdom" ]]; then echo "FAIL: $file: check_urdf $actual, VERDICTS.tsv says $urdfdom" >&2; fail=1; fi
done <"$corpus/VERDICTS.tsv"
((n >= 60)) || { echo "FAIL: only $n files in VERDICTS.tsv" >&2; exit 1; }
exit $fail
