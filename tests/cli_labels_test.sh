#!/usr/bin/env bash
# arges seg-eval --labels on the benchmark's own human segmentations: cli_labels_test.sh ARGES
# PSB WORKDIR. For a mesh N, each human segmentation K is given as the labels under test
# (LDIR/N.seg) and scored against the other humans of N (a copy of the benchmark folder whose
# seg/N/ lacks K). The mean over K must be the mesh's human-vs-human figure, computed by the
# library's evaluator (score_against_each_other, segmentation/scores.hpp), whose means over the
# benchmark reproduce the published human row (tests/test_cgal_segmentation.cpp). Exit 77 (a
# skip) when PSB is empty. The tolerance, 1e-6, is the rounding of the JSON's six significant
# digits averaged over the humans.
set -euo pipefail
arges="$1"
psb="$2"
work="$3"
[[ -n "$psb" && -d "$psb/seg" ]] || { echo "no PSB: skipped"; exit 77; }
fail() { echo "cli labels test: $*" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work"

# mesh, then its human-vs-human RI, HD, GCE, LCE, CD (the library's figures, 9 digits).
check() {
  local n="$1"; shift
  local expected=("$@") sums="" count=0
  for human in "$psb/seg/$n"/*.seg; do
    local mini="$work/$n/$(basename "$human" .seg)"
    mkdir -p "$mini/off" "$mini/seg/$n" "$mini/labels"
    printf 'path\tclass\noff/%s.off\tC\n' "$n" >"$mini/labels.tsv"
    ln -s "$psb/off/$n.off" "$mini/off/$n.off"
    for other in "$psb/seg/$n"/*.seg; do
      [[ "$other" == "$human" ]] || ln -s "$other" "$mini/seg/$n/"
    done
    ln -s "$human" "$mini/labels/$n.seg"
    "$arges" seg-eval "$mini" --labels "$mini/labels" --json >"$mini/out.json" 2>"$mini/err.txt" ||
      fail "seg-eval --labels on $human: $(cat "$mini/err.txt")"
    # The "all" object's RI, HD, GCE, LCE, CD.
    sums+="$(sed -E 's/.*"all": \{"RI": ([^,]*), "HD": ([^,]*), "Rm": [^,]*, "Rf": [^,]*, "GCE": ([^,]*), "LCE": ([^,]*), "CD": ([^,]*),.*/\1 \2 \3 \4 \5/' "$mini/out.json")"$'\n'
    count=$((count + 1))
  done
  echo "$sums" | awk -v n="$n" -v want="${expected[*]}" -v k="$count" '
    NF == 5 { for (i = 1; i <= 5; ++i) s[i] += $i }
    END {
      split(want, w, " "); split("RI HD GCE LCE CD", name, " ")
      for (i = 1; i <= 5; ++i) {
        got = s[i] / k
        if (got - w[i] > 1e-6 || w[i] - got > 1e-6) {
          printf "mesh %s: %s of seg-eval --labels %.9f, human-vs-human %.9f\n", n, name[i], got, w[i]
          bad = 1
        }
      }
      exit bad
    }' || fail "seg-eval --labels does not reproduce the human figures"
  echo "mesh $n: $count human segmentations, each against the others: as the evaluator"
}

check 161 0.039976515 0.033177318 0.036443583 0.026228471 0.029056171
check 301 0.127899189 0.124419183 0.099232910 0.062138954 0.133078691
