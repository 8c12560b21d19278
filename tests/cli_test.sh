#!/usr/bin/env bash
# Tests of the arges tool as a user runs it: arges_cli_test ARGES WORKDIR.
# Generates creatures, segments one, indexes six of two kinds, queries and evaluates, and
# checks that a broken file gets a message naming it and exit status 1, and that every command
# follows one exit status: 0 ok, 1 an error in the input or the work, 2 a usage error.
set -euo pipefail
arges="$1"
work="$2"
rm -rf "$work" && mkdir -p "$work" && cd "$work"
fail() { echo "cli test: $*" >&2; exit 1; }

printf 'path\tclass\n' >labels.tsv
for k in 2 5; do
  for s in 1 2 3; do
    "$arges" creature "c${k}_$s.off" --limbs "$k" --bend 0.$s --jitter 0.1 --seed "$s" \
      --vertices 1500 >/dev/null
    printf 'c%s_%s.off\tlimbs%s\n' "$k" "$s" "$k" >>labels.tsv
  done
done

"$arges" segment c5_1.off --json --svg c5.svg --ply c5.ply --seg c5.seg >seg.json
[[ $(grep -o '"kind": "protrusion"' seg.json | wc -l) -eq 5 ]] ||
  fail "segment: not 5 protrusions: $(cat seg.json)"
[[ $(wc -l <c5.seg) -eq $(grep -o '"faces": [0-9]*' seg.json | head -1 | tr -dc 0-9) ]] ||
  fail "segment --seg: not one line per face"
grep -q '<svg' c5.svg || fail "segment --svg wrote no SVG"
head -1 c5.ply | grep -q ply || fail "segment --ply wrote no PLY"

"$arges" index labels.tsv -o db.arges >index.txt 2>&1 || fail "index: $(cat index.txt)"
"$arges" index labels.tsv -o db.arges >again.txt 2>&1 || fail "index again: $(cat again.txt)"
grep -q "0 indexed" again.txt || fail "index again recomputed: $(cat again.txt)"
"$arges" query db.arges c2_1.off -k 3 --json >query.json || fail "query"
grep -q '"c2_1.off"' query.json || fail "query: the object itself is not in its ranking"
# The default attributes prune: at least the k answers are matched, at most the 6 objects.
matched=$(grep -o '"matched": [0-9]*' query.json | tr -dc 0-9)
[[ -n $matched && $matched -ge 3 && $matched -le 6 ]] || fail "query: matched '$matched'"
"$arges" eval db.arges --json --pr pr.svg >eval.json || fail "eval"
grep -q '"queries": 6' eval.json || fail "eval: not 6 queries: $(cat eval.json)"
grep -q '<svg' pr.svg || fail "eval --pr wrote no SVG"
# Fusion with a global descriptor, the default: eval ranks by it (+G); --fuse-weight 0 ranks
# as a DB indexed without it; a huge weight as the whole objects' DB alone.
grep -q '"method": "[^"]*+G"' eval.json || fail "eval of the default DB: not fused (+G)"
"$arges" index labels.tsv -o parts.arges --global-weight 0 >/dev/null 2>&1 ||
  fail "index --global-weight 0"
"$arges" index labels.tsv -o glob.arges --method whole >/dev/null 2>&1 || fail "index --method whole"
scores() { grep -o "\"$2\": {\"method\": \"[^\"]*\", \"all\": {[^}]*}" "$1" | grep -o '"all": {[^}]*}'; }
all() { grep -o '"all": {[^}]*}' "$1"; }
"$arges" eval parts.arges --json >parts.json || fail "eval parts"
grep -q '"method": "[^"]*/MT"' parts.json || fail "eval --global-weight 0: fused: $(cat parts.json)"
"$arges" eval glob.arges --json >glob.json || fail "eval glob"
"$arges" eval db.arges --fuse-weight 0,1e6 --json >fuse.json || fail "eval --fuse-weight 0,1e6"
[[ "$(scores fuse.json 'db.arges w=0')" == "$(all parts.json)" ]] ||
  fail "eval --fuse-weight 0: not the parts' scores: $(cat fuse.json)"
[[ "$(scores fuse.json 'db.arges w=1e+06')" == "$(all glob.json)" ]] ||
  fail "eval --fuse-weight 1e6: not the whole objects' scores: $(cat fuse.json)"
# A DB indexed without the global descriptors cannot be fused; nor can its weight change.
"$arges" eval parts.arges --fuse-weight 0.2 >nofuse.txt 2>&1 && fail "eval fused a DB without"
grep -q "parts.arges: .*global-weight" nofuse.txt || fail "eval --fuse-weight: $(cat nofuse.txt)"
"$arges" index labels.tsv -o parts.arges --global-weight 0.3 >again.txt 2>&1 &&
  fail "index resumed with another --global-weight"
grep -q "built with the global weight 0, not 0.3" again.txt || fail "index: $(cat again.txt)"
# With --html, each row has its own worst queries.
"$arges" eval db.arges --fuse-weight 0,0.2 --html fused.html >/dev/null 2>&1 ||
  fail "eval --fuse-weight --html"
[[ $(grep -o '<h3>The worst query' fused.html | wc -l) -eq 2 ]] ||
  fail "eval --fuse-weight --html: not a section of worst queries per row"
"$arges" eval db.arges --half odd --json >half.json || fail "eval --half odd"
grep -q '"queries": 4' half.json || fail "eval --half odd: not 4 queries: $(cat half.json)"
# Node weights: a row per rule; a query under area weights matches every object in full.
"$arges" eval db.arges --node-weights uniform,area --json >nw.json 2>/dev/null ||
  fail "eval --node-weights uniform,area"
grep -q '"db.arges nw=area": {"method": "[^"]*+G nw=area"' nw.json ||
  fail "eval --node-weights: no row of area weights: $(cat nw.json)"
"$arges" query db.arges c2_1.off -k 2 --node-weights sqrt_area --json >nwq.json 2>/dev/null ||
  fail "query --node-weights sqrt_area"
grep -q '"matched": 6' nwq.json || fail "query --node-weights: not a full scan: $(cat nwq.json)"

# Two shards merged are the single run's database, byte for byte (labels order kept).
"$arges" index labels.tsv -o s0.arges --shard 0/2 >/dev/null 2>&1 || fail "index --shard 0/2"
"$arges" index labels.tsv -o s1.arges --shard 1/2 >/dev/null 2>&1 || fail "index --shard 1/2"
"$arges" merge s1.arges s0.arges -o merged.arges 2>/dev/null || fail "merge"
cmp -s merged.arges db.arges || fail "merged shards differ from the single run's database"
# The same with GNU parallel, as docs/python.md shows it (skipped where parallel is absent).
if command -v parallel >/dev/null; then
  parallel --will-cite "$arges" index labels.tsv -o gp{}.arges --shard {}/3 ::: 0 1 2 \
    >/dev/null 2>&1 || fail "index --shard under GNU parallel"
  "$arges" merge gp0.arges gp1.arges gp2.arges -o gpmerged.arges 2>/dev/null || fail "merge of 3"
  cmp -s gpmerged.arges db.arges || fail "GNU parallel's merged shards differ from the single run's"
else
  echo "cli test: GNU parallel is absent, its sharded run is not tested" >&2
fi

# Ctrl-C during index: no mesh is started after it, those finished are saved (exit status
# 130), and the same command continues with the others.
mkdir -p many
{ printf 'path\tclass\n'; for i in $(seq 1 60); do cp c5_1.off "many/m$i.off"; printf 'm%s.off\tk\n' "$i"; done; } \
  >many/labels.tsv
"$arges" index many/labels.tsv -o many.arges --threads 1 --save-every 1000 2>stop.txt &
pid=$!
sleep 1
kill -INT "$pid"
status=0
wait "$pid" || status=$?
[[ $status -eq 130 ]] || fail "index stopped by SIGINT: exit status $status: $(cat stop.txt)"
grep -q "stopped; .* the same command continues" stop.txt || fail "index stopped: $(cat stop.txt)"
"$arges" index many/labels.tsv -o many.arges --threads 1 >again.txt 2>&1 || fail "index after a stop"
kept=$(grep -o '[0-9]* already present' again.txt | tr -dc 0-9)
[[ $kept -gt 0 && $kept -lt 60 ]] || fail "index kept $kept meshes of 60 when stopped: $(cat again.txt)"
grep -q "; 60 objects" again.txt || fail "index after a stop: $(cat again.txt)"

# Why two objects match (docs/matching.md): the pairs of parts as JSON and a picture, from meshes or
# from a database by name, at the distance query ranks by.
"$arges" match c5_1.off c5_2.off --json --svg match.svg >match.json || fail "match"
[[ $(grep -o '"a": [0-9]*, "b": [0-9]*' match.json | wc -l) -eq 6 ]] ||
  fail "match: not six pairs of five limbs and the cores: $(cat match.json)"
grep -q '"deleted": \[\]' match.json || fail "match: parts deleted: $(cat match.json)"
grep -q '<pattern id="match-hatch"' match.svg || fail "match --svg wrote no picture"
"$arges" match c5_1.off c2_1.off --json >m52.json || fail "match 5 and 2 limbs"
[[ $(grep -o '"b": -1' m52.json | wc -l) -eq 3 ]] ||
  fail "match: three of five limbs should have no counterpart among two: $(cat m52.json)"
"$arges" match --db db.arges c5_1.off c2_2.off --json >mdb.json || fail "match --db"
"$arges" query db.arges c5_1.off -k 6 --json >q5.json || fail "query c5_1"
ranked=$(grep -o '"name": "c2_2.off", "class": "limbs2", "distance": [0-9.e-]*' q5.json | sed 's/.* //')
matched=$(grep -o '"distance": [0-9.e-]*' mdb.json | sed 's/.* //')
awk -v a="$ranked" -v b="$matched" 'BEGIN { d = a - b; exit !(a != "" && d < 1e-9 && d > -1e-9) }' ||
  fail "match --db distance $matched, query ranks by $ranked"
# The pages: one picture per object; a mesh moved since indexing gets a note in its cell.
"$arges" query db.arges c5_1.off -k 5 --html page.html 2>page.txt || fail "query --html: $(cat page.txt)"
[[ $(grep -o '<div class="pic">' page.html | wc -l) -eq 6 ]] || fail "query --html: not 6 pictures"
grep -q 'src=\|href=\|<script src' page.html && fail "query --html: the page refers to other files"
mv c2_3.off moved.off
"$arges" query db.arges c5_1.off -k 6 --html moved.html &>/dev/null || fail "query --html, a mesh moved"
mv moved.off c2_3.off
[[ $(grep -o '<div class="pic">' moved.html | wc -l) -eq 6 ]] || fail "query --html: moved mesh drawn"
grep -q 'c2_3.off: no such mesh (moved since indexing?)' moved.html ||
  fail "query --html: no note for the moved mesh"
"$arges" eval db.arges --html eval.html 2>/dev/null >/dev/null || fail "eval --html"
grep -q '<table class="scores">' eval.html || fail "eval --html: no table"
[[ $(grep -o '<div class="pic">' eval.html | wc -l) -eq 8 ]] ||
  fail "eval --html: not a worst query and three answers per class"

# The intrinsic profile attributes with an option of theirs, recorded and checked on resume;
# a key the policy does not have is a usage error (status 2).
"$arges" index labels.tsv -o profile.arges --attributes profile --attribute-options bands=4 \
  >profile.txt 2>&1 || fail "index --attributes profile: $(cat profile.txt)"
"$arges" eval profile.arges --json >profile.json || fail "eval of a profile DB"
grep -q '"queries": 6' profile.json || fail "eval profile: $(cat profile.json)"
"$arges" index labels.tsv -o profile.arges --attribute-options bands=6 >pr6.txt 2>&1 &&
  fail "index accepted other attribute options for an existing database"
grep -q "built with the attribute options bands=4, not 6" pr6.txt || fail "index: $(cat pr6.txt)"
status=0
"$arges" index labels.tsv -o p2.arges --attributes profile --attribute-options spheres=3 \
  >pbad.txt 2>&1 || status=$?
[[ $status -eq 2 ]] || fail "--attribute-options with a foreign key: status $status"
grep -q 'profile has no option "spheres"' pbad.txt || fail "index: $(cat pbad.txt)"

# The global baseline beside the paper's parts: one table, one row per method and class.
"$arges" index labels.tsv -o global.arges --method whole --attributes crsp >global.txt 2>&1 ||
  fail "index --method whole: $(cat global.txt)"
"$arges" index labels.tsv -o global.arges --method paper >mixed.txt 2>&1 &&
  fail "index accepted another segmentation for an existing database"
grep -q "built with the segmentation whole" mixed.txt || fail "index: $(cat mixed.txt)"
"$arges" eval db.arges global.arges --classes limbs5 --pr both.svg >both.txt 2>/dev/null ||
  fail "eval of two databases"
[[ $(grep -c '^limbs5 ' both.txt) -eq 2 ]] || fail "eval: not one row per method: $(cat both.txt)"
grep -q '^Selected *EMD-CRSP+PROFILE/MT+G *3 ' both.txt || fail "eval --classes: $(cat both.txt)"
grep -q '^Selected *CRSP global *3 ' both.txt || fail "eval --classes: $(cat both.txt)"
grep -q 'limbs2' both.txt && fail "eval --classes kept another class: $(cat both.txt)"
[[ $(grep -c '<polyline' both.svg) -eq 2 ]] || fail "eval --pr: not one curve per database"

# A database of other segmentation options: recorded, resumed without them, read back by
# eval, and refused with yet other options.
"$arges" index labels.tsv -o g4.arges --method paper --group-factor 0.4 >g4.txt 2>&1 ||
  fail "index --group-factor: $(cat g4.txt)"
"$arges" index labels.tsv -o g4.arges >g4again.txt 2>&1 ||
  fail "resume without the options: $(cat g4again.txt)"
grep -q "0 indexed" g4again.txt || fail "resume recomputed: $(cat g4again.txt)"
"$arges" eval g4.arges >g4eval.txt 2>&1 || fail "eval of a DB with other options: $(cat g4eval.txt)"
"$arges" index labels.tsv -o g4.arges --group-factor 0.3 >g3.txt 2>&1 &&
  fail "index accepted other segmentation options for an existing database"
# The values as a user types them: the shortest text that reads back to the same double (what
# the file records; earlier files recorded 17 digits).
built="g4.arges: built with the segmentation options group_factor=0.4"
grep -q "$built, not 0.3 (the command line: --group-factor 0.3)" g3.txt ||
  fail "index: $(cat g3.txt)"
# Every option that differs, a number, an enum, a bool, each with the recorded and the given
# value, in the order of the database's parameters.
"$arges" index labels.tsv -o g4.arges --length-weighted --delta 0.55 --linkage representative \
  --group-factor 0.3 >gmany.txt 2>&1 && fail "index accepted other segmentation options"
many="$built, not 0.3; linkage=transitive, not representative; delta=0.4, not 0.55"
grep -q "$many; length_weighted=0, not 1 (the command line: " gmany.txt ||
  fail "index: $(cat gmany.txt)"
# An option typed at its default value is another value than the database's all the same; the
# database's own value (in any text that reads as the same number), or the default on a
# database built with it, is no change.
"$arges" index labels.tsv -o g4.arges --group-factor 0.5 >g5.txt 2>&1 &&
  fail "index accepted --group-factor 0.5 (the default) for a database built with 0.4"
grep -q "$built, not 0.5 (the command line: --group-factor 0.5)" g5.txt ||
  fail "index: $(cat g5.txt)"
"$arges" index labels.tsv -o g4.arges --group-factor=0.4 >g4same.txt 2>&1 ||
  fail "index refused the database's own option: $(cat g4same.txt)"
grep -q "0 indexed" g4same.txt || fail "resume recomputed: $(cat g4same.txt)"
"$arges" index labels.tsv -o g4.arges --group-factor 0.400 >g4same.txt 2>&1 ||
  fail "index refused the database's own option as 0.400: $(cat g4same.txt)"
"$arges" index labels.tsv -o db.arges --persistence 0.15 --min-height 0.18 --cut jump >dbsame.txt 2>&1 ||
  fail "index refused the default options on a default database: $(cat dbsame.txt)"

# An option of another method than the database's would be ignored: refused, naming the
# option, its method and the database's (exit status 1, as the other disagreements with the
# file); on a new database, one of another method than --method is a usage error (below).
"$arges" index labels.tsv -o db.arges --clusters 5 >foreign.txt 2>&1 &&
  fail "index accepted --clusters (sdf) for a merge_tree database"
no_option="built with the segmentation merge_tree, which has no option"
grep -q "db.arges: $no_option --clusters (an option of sdf)" foreign.txt ||
  fail "index: $(cat foreign.txt)"
"$arges" index labels.tsv -o global.arges --delta 0.3 >foreign.txt 2>&1 &&
  fail "index accepted --delta (paper) for a whole database"
no_option="built with the segmentation whole, which has no option"
grep -q "global.arges: $no_option --delta (an option of paper)" foreign.txt ||
  fail "index: $(cat foreign.txt)"
# An sdf database of one mesh: its options are taken, the paper's refused.
printf 'path\tclass\nc2_1.off\tlimbs2\n' >one.tsv
"$arges" index one.tsv -o sdf.arges --method sdf --clusters 3 --smoothing-lambda 0.3 >sdf.txt 2>&1 ||
  fail "index --method sdf --clusters: $(cat sdf.txt)"
"$arges" index one.tsv -o sdf.arges --clusters 3 --smoothing-lambda 0.30 >sdf.txt 2>&1 ||
  fail "index refused an sdf database's own options: $(cat sdf.txt)"
"$arges" index one.tsv -o sdf.arges --clusters 4 >sdf.txt 2>&1 &&
  fail "index accepted --clusters 4"
grep -q "sdf.arges: built with the segmentation options clusters=3, not 4 (" sdf.txt ||
  fail "index: $(cat sdf.txt)"
"$arges" index one.tsv -o sdf.arges --r-max 1.2 >sdf.txt 2>&1 &&
  fail "index accepted --r-max (paper)"
no_option="built with the segmentation sdf, which has no option"
grep -q "sdf.arges: $no_option --r-max (an option of paper)" sdf.txt || fail "index: $(cat sdf.txt)"
# (Into a file: grep -q stops reading at the match, and a help longer than one write would
# then die of SIGPIPE, which pipefail reports as a failure.)
"$arges" seg-eval --help >help.txt
grep -q -- "--method paper|merge_tree|sdf" help.txt || fail "seg-eval --help"
"$arges" segment c5_1.off --method paper --group-factor half >bad.txt 2>&1 &&
  fail "segment accepted --group-factor half"
grep -q -- '--group-factor wants a number in \[0, 10\], not "half"' bad.txt || fail "bad number: $(cat bad.txt)"

# segment and seg-eval refuse an option that no method of the run has, which it would ignore
# (a usage error, as index's on a new database), and take the options of their methods.
"$arges" segment c2_1.off --method whole --delta 0.3 >foreign.txt 2>&1 &&
  fail "segment accepted --delta (paper) with --method whole"
grep -q "the segmentation whole has no option --delta (an option of --method paper)" \
  foreign.txt || fail "segment --method whole --delta: $(cat foreign.txt)"
"$arges" segment c2_1.off --method paper --delta 0.3 --length-weighted >own.txt 2>&1 ||
  fail "segment refused the paper's own options: $(cat own.txt)"
# A benchmark folder of one mesh, its human segmentation the paper's own.
mkdir -p bench/off bench/seg/c2_1
cp c2_1.off bench/off/
printf 'path\tclass\noff/c2_1.off\tlimbs2\n' >bench/labels.tsv
"$arges" segment c2_1.off --seg bench/seg/c2_1/c2_1_0.seg >/dev/null
# --delta is the paper's, listed second; --clusters is sdf's, which is not listed, whatever
# comes before it.
"$arges" seg-eval bench --method whole,paper --delta 0.3 --json >own.txt 2>&1 ||
  fail "seg-eval refused an option of a listed method: $(cat own.txt)"
grep -q '"whole": ' own.txt || fail "seg-eval --method whole,paper: $(cat own.txt)"
"$arges" seg-eval bench --method paper,whole --delta 0.3 --clusters 3 >foreign.txt 2>&1 &&
  fail "seg-eval accepted --clusters (sdf) with --method paper,whole"
grep -q "the segmentations paper, whole have no option --clusters (an option of --method sdf)" \
  foreign.txt || fail "seg-eval --method paper,whole --clusters: $(cat foreign.txt)"
# Labels given (the human one itself): a row named labels, at zero error.
mkdir -p bench/mine
cp bench/seg/c2_1/c2_1_0.seg bench/mine/c2_1.seg
"$arges" seg-eval bench --labels bench/mine >mine.txt 2>&1 ||
  fail "seg-eval --labels: $(cat mine.txt)"
grep -Eq "^all +labels +1 +0\.000" mine.txt || fail "seg-eval --labels row: $(cat mine.txt)"

# The exit status of every command arges --help lists: a usage error (an unknown option, a
# missing value, a bad value) is 2, with the command's usage line; a missing input file (for
# creature: an output in a missing folder) is 1; --help is 0 and states the convention.
run() { "$arges" "$@" >/dev/null 2>status.txt && status=0 || status=$?; }
expect() {
  local want="$1"
  shift
  run "$@"
  [[ $status -eq $want ]] || fail "arges $*: exit status $status, not $want: $(cat status.txt)"
  if [[ $want -eq 2 ]]; then
    grep -q "^usage: arges $1 " status.txt || fail "arges $*: no usage line: $(cat status.txt)"
  fi
}
commands=$("$arges" --help | sed -n '/^commands:/,/^$/p' | sed -n 's/^  \([a-z-]*\) .*/\1/p')
[[ $(wc -w <<<"$commands") -ge 7 ]] || fail "arges --help lists no commands: $commands"
for command in $commands; do
  expect 2 "$command" --no-such-option
  "$arges" "$command" --help >help.txt || fail "arges $command --help: exit status $?"
  grep -q "Exit status: 0 ok, 1 error in the input or the work, 2 usage error" help.txt ||
    fail "arges $command --help states no exit status: $(cat help.txt)"
  case "$command" in
    segment)
      expect 2 segment c5_1.off --svg
      expect 2 segment c5_1.off --base-vertices 2.5
      expect 2 segment c5_1.off --clusters 5
      grep -q "merge_tree (the default --method) has no option --clusters (an option of --method sdf)" \
        status.txt || fail "segment --clusters: $(cat status.txt)"
      expect 2 segment c5_1.off --method sdf --length-weighted
      expect 2 segment c5_1.off --max-hole-perimeter x
      expect 2 segment c5_1.off --strict --max-patch-area 0.2
      expect 1 segment no-such.off ;;
    seg-eval)
      expect 2 seg-eval . --labels
      expect 2 seg-eval . --limit none
      expect 2 seg-eval bench --method sdf,whole --delta 0.3
      grep -q "the segmentations sdf, whole have no option --delta (an option of --method paper)" \
        status.txt || fail "seg-eval --method sdf,whole --delta: $(cat status.txt)"
      expect 2 seg-eval bench --r-max 1.2 --method sdf
      # --labels runs no segmentation: its options and --method would be ignored.
      expect 2 seg-eval bench --labels bench --delta 0.3
      grep -q "no segmentation runs, so --delta has no effect" status.txt ||
        fail "seg-eval --labels --delta: $(cat status.txt)"
      expect 2 seg-eval bench --labels bench --method sdf
      expect 1 seg-eval no-such-folder ;;
    index)
      expect 2 index labels.tsv -o
      expect 2 index labels.tsv -o new.arges --threads 0
      expect 2 index labels.tsv -o new.arges --clusters 5
      grep -q "merge_tree (the default --method) has no option --clusters (an option of --method sdf)" \
        status.txt || fail "index --clusters: $(cat status.txt)"
      expect 2 index labels.tsv -o new.arges --method sdf --delta 0.3
      grep -q "the segmentation sdf has no option --delta (an option of --method paper)" \
        status.txt || fail "index --method sdf --delta: $(cat status.txt)"
      expect 2 index labels.tsv -o new.arges --method whole --length-weighted
      expect 2 index labels.tsv -o new.arges --method whole --global-weight 0.2
      expect 2 index labels.tsv -o new.arges --global-weight -0.1
      expect 1 index no-such.tsv -o new.arges ;;
    merge)
      expect 2 merge db.arges -o
      expect 2 merge db.arges
      expect 1 merge no-such.arges -o new.arges ;;
    query)
      expect 2 query db.arges c2_1.off -k
      expect 2 query db.arges c2_1.off --amplifier cube
      expect 2 query db.arges c2_1.off --node-weights volume
      expect 2 query db.arges c2_1.off --labels labels.tsv
      expect 1 query db.arges no-such.off
      expect 1 query no-such.arges c2_1.off ;;
    match)
      expect 2 match c5_1.off
      expect 2 match c5_1.off c5_2.off --labels labels.tsv
      expect 2 match c5_1.off c5_2.off --attributes none
      expect 2 match --db db.arges c5_1.off c5_2.off --method paper
      expect 1 match c5_1.off no-such.off
      expect 1 match --db db.arges c5_1.off no-such ;;
    eval)
      expect 2 eval db.arges --node-weights area^-1
      expect 2 eval db.arges --labels labels.tsv
      expect 2 eval db.arges --pr
      expect 2 eval db.arges --classes ,
      expect 2 eval db.arges --half third
      expect 2 eval db.arges --fuse-weight -1
      expect 2 eval db.arges --fuse-weight 0.2,x
      expect 2 eval db.arges --fuse glob.arges
      expect 1 eval no-such.arges ;;
    creature)
      expect 2 creature new.off --limbs
      expect 2 creature new.off --limbs 9
      expect 1 creature no-such-folder/new.off ;;
    holes)
      expect 2 holes labels.tsv holed --holes 3
      expect 2 holes labels.tsv holed --seed x
      expect 1 holes no-such.tsv holed ;;
    *) fail "no exit status checks for the command $command" ;;
  esac
done
[[ ! -e new.arges && ! -e new.off ]] || fail "a command that failed wrote its output"
expect 1 index labels.tsv -o g4.arges --group-factor 0.5
run no-such-command
[[ $status -eq 2 ]] || fail "arges no-such-command: exit status $status, not 2"
run
[[ $status -eq 2 ]] || fail "arges without a command: exit status $status, not 2"

# No command writes over one of its inputs (docs/safety.md): refused with exit status 2, the
# message naming both paths, whether the same file is named as it is, through "./", a symbolic
# or a hard link; the input is left as it was.
cp c5_1.off keep.off
ln -sf c5_1.off sym.off
ln -f c5_1.off hard.off
refused() {  # refused INPUT COMMAND...: exit status 2, INPUT named, INPUT unchanged
  local input="$1"
  shift
  cp "$input" before.bin
  status=0
  "$arges" "$@" >/dev/null 2>refused.txt || status=$?
  [[ $status -eq 2 ]] || fail "arges $*: exit status $status, not 2: $(cat refused.txt)"
  grep -q "$input" refused.txt || fail "arges $*: the input is not named: $(cat refused.txt)"
  grep -q "refused\|would be replaced\|would replace" refused.txt ||
    fail "arges $*: $(cat refused.txt)"
  cmp -s "$input" before.bin || fail "arges $*: the input $input changed"
}
refused c5_1.off segment c5_1.off --ply c5_1.off
refused c5_1.off segment c5_1.off --svg ./c5_1.off
refused sym.off segment sym.off --seg hard.off
refused sym.off segment c5_1.off --seg sym.off
refused db.arges query db.arges c5_1.off --html db.arges
refused c5_1.off query db.arges c5_1.off --html ./c5_1.off
refused db.arges eval db.arges --pr db.arges
refused db.arges eval db.arges --html ./db.arges
refused c5_1.off merge db.arges -o c5_1.off
refused labels.tsv index labels.tsv -o labels.tsv
refused c2_1.off index labels.tsv -o c2_1.off
refused labels.tsv holes labels.tsv .
refused c5_1.off match c5_1.off c2_1.off --svg c5_1.off
cmp -s c5_1.off keep.off || fail "an input was changed"
rm -f sym.off hard.off
# Merging into one of the inputs is how a database grows by a shard: allowed.
cp db.arges grown.arges
"$arges" merge grown.arges s0.arges -o grown.arges 2>/dev/null || fail "merge into an input"
cmp -s grown.arges db.arges || fail "merge into an input: not the same database"
# Outputs are written to a temporary file renamed into place: none is left behind.
ls ./*.tmp* >/dev/null 2>&1 && fail "a temporary file was left: $(ls ./*.tmp*)"

# Another mesh under a name the database holds, or another class: computed again (a content
# hash and size per object, database file version 8), never kept stale under the new class.
mkdir -p X Y
cp c2_1.off X/a.off && cp c5_1.off Y/a.off && cp c2_2.off X/b.off && cp c2_2.off Y/b.off
printf 'path\tclass\na.off\tlimbs2\nb.off\tlimbs2\n' >X/labels.tsv
printf 'path\tclass\na.off\tlimbs5\nb.off\tlimbs2\n' >Y/labels.tsv
"$arges" index X/labels.tsv -o xy.arges >/dev/null 2>&1 || fail "index X"
"$arges" index Y/labels.tsv -o xy.arges >xy.txt 2>&1 || fail "index Y: $(cat xy.txt)"
grep -q "computed again a.off: its class changed (limbs2, now limbs5)" xy.txt ||
  fail "index Y: a.off not computed again: $(cat xy.txt)"
grep -q "1 indexed, 0 skipped, 1 already present, 1 computed again" xy.txt ||
  fail "index Y: $(cat xy.txt)"
"$arges" query xy.arges c5_1.off -k 1 --json >xy.json 2>/dev/null || fail "query xy"
grep -q '"rank": 1, "name": "a.off", "class": "limbs5"' xy.json ||
  fail "index Y: a.off is not Y's mesh: $(cat xy.json)"
cp c5_2.off Y/a.off  # the same class, another file
"$arges" index Y/labels.tsv -o xy.arges >xy.txt 2>&1 || fail "index Y again"
grep -q "computed again a.off: its mesh file changed" xy.txt || fail "index Y: $(cat xy.txt)"

# A repair that would lose most of the mesh (one vertex sent to 1e7): refused, naming the file
# and how much; allowed with --max-loss.
awk 'NR > 2 && NF == 3 && !done { $1 = "1e7"; done = 1 } { print }' c2_1.off >far.off
status=0
"$arges" segment far.off 2>far.txt >/dev/null || status=$?
[[ $status -eq 1 ]] || fail "segment of a far vertex: exit status $status: $(cat far.txt)"
grep -q "far.off: .*it would remove or reshape [0-9]* of the [0-9]* faces (100 % of the faces" \
  far.txt || fail "segment of a far vertex: $(cat far.txt)"
"$arges" segment far.off --max-loss 1 >/dev/null 2>&1 || fail "--max-loss 1"
"$arges" index labels.tsv -o loss.arges --max-loss 0.5 >/dev/null 2>&1 ||
  fail "index --max-loss"
"$arges" index labels.tsv -o loss.arges --max-loss 0.2 >loss.txt 2>&1 &&
  fail "index resumed with another --max-loss"
grep -q "max_loss=0.5" loss.txt || fail "index --max-loss: $(cat loss.txt)"

# --seg writes a label per face of the file, whatever the repair removed: a duplicated face.
faces=$(awk 'NR == 2 { print $2 }' c2_1.off)
awk -v f="$faces" 'NR == 2 { $2 = f + 1 } { print } NF == 4 { last = $0 } END { print last }' \
  c2_1.off >dup.off
"$arges" segment dup.off --seg dup.seg --json >dup.json 2>/dev/null || fail "segment dup.off"
grep -q '"duplicate_faces_removed": 1' dup.json || fail "dup.off: not repaired: $(cat dup.json)"
[[ $(wc -l <dup.seg) -eq $((faces + 1)) ]] || fail "--seg: not one label per face of the file"
"$arges" segment c2_1.off --seg c2.seg >/dev/null
[[ "$(head -n "$faces" dup.seg)" == "$(cat c2.seg)" ]] ||
  fail "--seg: the kept faces' labels differ from the valid mesh's"

# --json is valid JSON whatever the bytes of a file name (invalid UTF-8 as U+FFFD).
bad=$'bad\xff\xc3(.off'
cp c2_1.off "$bad"
"$arges" segment "$bad" --json >bad.json || fail "segment of a non-UTF-8 name"
python3 -m json.tool bad.json >/dev/null || fail "segment --json: not valid JSON: $(cat bad.json)"
grep -q '"mesh": "bad\\ufffd\\ufffd(.off"' bad.json || fail "segment --json: $(head -c 80 bad.json)"
"$arges" query db.arges "$bad" --json >bad.json 2>/dev/null || fail "query of a non-UTF-8 name"
python3 -m json.tool bad.json >/dev/null || fail "query --json: not valid JSON: $(cat bad.json)"
name=$'caf\xc3\xa9.off'  # valid UTF-8 passes through
cp c2_1.off "$name"
"$arges" segment "$name" --json |
  python3 -c 'import json, sys; assert json.load(sys.stdin)["mesh"] == "caf\u00e9.off"' ||
  fail "segment --json: valid UTF-8 not kept"

printf 'OFF\n100 4 0\n0 0 0\n1 0 0\n' >broken.off
if "$arges" segment broken.off 2>err.txt >/dev/null; then fail "a truncated file was accepted"; fi
grep -q "broken.off" err.txt || fail "the error does not name the file: $(cat err.txt)"
grep -q "truncated" err.txt || fail "the error does not name the defect: $(cat err.txt)"
echo "cli test: all checks passed"
