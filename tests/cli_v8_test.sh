#!/usr/bin/env bash
# Database files of version 8 (tests/data/v8/README.md) still load: arges_cli_v8_test ARGES
# DATA WORKDIR. Their keys are renamed as they load (retrieval/database_file.hpp), queries give
# the answers and distances of the arges that wrote them, and a file merged from one is of the
# current version with the new keys.
set -euo pipefail
arges="$1"
data="$2"
work="$3"
rm -rf "$work" && mkdir -p "$work" && cd "$work"
fail() { echo "cli v8 test: $*" >&2; exit 1; }

for s in 1 2 3 4 5 6; do
  k=$((s % 2 + 2))
  "$arges" creature "c${k}_$s.off" --limbs "$k" --bend "0.$s" --jitter 0.1 --seed "$s" \
    --vertices 300 >/dev/null
done
for db in mt paper sdf; do
  "$arges" query "$data/$db.arges" c3_1.off -k 6 >query.txt 2>&1 || fail "query $db: $(cat query.txt)"
  grep -v " ms" query.txt >answers.txt
  diff "$data/$db.query.txt" answers.txt || fail "query $db: other answers than version 8's"
  "$arges" eval "$data/$db.arges" >eval.txt 2>&1 || fail "eval $db: $(cat eval.txt)"
  # Merged into a new file: the current version, the keys renamed, the same answers.
  "$arges" merge "$data/$db.arges" -o "$db.arges" >/dev/null 2>&1 || fail "merge $db"
  "$arges" query "$db.arges" c3_1.off -k 6 2>&1 | grep -v " ms" >again.txt
  diff "$data/$db.query.txt" again.txt || fail "query $db after merge: other answers"
done
grep -aq "base_vertices=64 " paper.arges || fail "paper.arges: no base_vertices"
grep -aq "base_vertices=64 " mt.arges || fail "mt.arges: no base_vertices"
grep -aq "linkage=transitive" paper.arges || fail "paper.arges: no linkage"
grep -aq "kept=per_degree" paper.arges || fail "paper.arges: no kept"
grep -aq "smoothing_lambda=0.26" sdf.arges || fail "sdf.arges: no smoothing_lambda"
for old in " B=" "grouping=" "coefficients=" " lambda="; do
  ! grep -aq -- "$old" paper.arges sdf.arges mt.arges || fail "an old key $old is left"
done
# Resuming an index of a version 8 file with a typed option that it recorded under an old key:
# the new key's flag, compared with the recorded value.
cp "$data/paper.arges" resume.arges
printf 'path\tclass\n' >labels.tsv
for f in c*.off; do printf '%s\t%s\n' "$f" "${f%%_*}" >>labels.tsv; done
"$arges" index labels.tsv -o resume.arges --base-vertices 64 --linkage transitive \
  >resume.txt 2>&1 || fail "index resumed on a version 8 file: $(cat resume.txt)"
grep -q "0 indexed, 0 skipped, 6 already present" resume.txt || fail "index: $(cat resume.txt)"
"$arges" index labels.tsv -o resume.arges --base-vertices 32 >resume.txt 2>&1 &&
  fail "index resumed with another --base-vertices"
grep -q "base_vertices=64, not 32" resume.txt || fail "index: $(cat resume.txt)"
echo "cli v8 test: ok"
