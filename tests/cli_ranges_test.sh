#!/usr/bin/env bash
# Every count and size of the arges tool has a range: arges_cli_ranges_test ARGES WORKDIR.
# A value out of its declared range (parameters.hpp `value_range`) is a usage error (exit 2)
# naming the option, the value and the range, at once, never a crash or a run of minutes; a
# database whose recorded parameters are out of range, or whose attributes are NaN, is refused
# naming the file (and the object), though its checksum is valid.
set -euo pipefail
arges="$1"
work="$2"
rm -rf "$work" && mkdir -p "$work" && cd "$work"
fail() { echo "cli ranges test: $*" >&2; exit 1; }

# expect STATUS PATTERN CMD...: CMD exits with STATUS within 20 s, its stderr matching PATTERN.
expect() {
  local want="$1" pattern="$2"
  shift 2
  local got=0
  timeout 20 "$@" >out.txt 2>err.txt || got=$?
  [[ $got -eq $want ]] || fail "$* exited $got, not $want: $(cat err.txt)"
  grep -Eq -e "$pattern" err.txt || fail "$*: the message does not match '$pattern': $(cat err.txt)"
}

printf 'path\tclass\n' >labels.tsv
for s in 1 2; do
  "$arges" creature "c$s.off" --limbs 3 --bend 0.$s --vertices 800 --seed "$s" >/dev/null
  printf 'c%s.off\tthree\n' "$s" >>labels.tsv
done

# The segmentation options: counts and sizes out of range, each named with its range.
for opt in --steps --handles --smoothing --crease-smoothing --base-vertices --steps \
           --crease-levels --window; do
  expect 2 "^arges segment: $opt wants an integer in \[[0-9]+, [0-9]+\], not \"99999999\"" \
    "$arges" segment c1.off $opt 99999999
done
expect 2 'arges segment: --steps wants an integer in \[1, 100\], not "3.5"' \
  "$arges" segment c1.off --method paper --steps 3.5
expect 2 '--crease wants a number in \[0, 3.2\], not "1e308"' "$arges" segment c1.off --crease 1e308
expect 2 '--step wants a number in 0 or \[0.001, 1\], not "1e-300"' \
  "$arges" segment c1.off --step 1e-300
expect 2 '--persistence wants a number in \[0, 1\], not "nan"' \
  "$arges" segment c1.off --persistence nan
expect 2 '--clusters wants an integer in \[1, 64\], not "99999999"' \
  "$arges" segment c1.off --method sdf --clusters 99999999
expect 2 '--clusters wants an integer in \[1, 64\], not "0"' \
  "$arges" segment c1.off --method sdf --clusters 0
# In range: the ends run.
"$arges" segment c1.off --step 0 --steps 1000 --handles 1024 >/dev/null ||
  fail "segment at the ends of the ranges"

# The creature's options.
expect 2 '--jitter wants a number in \[0, 0.9\], not "1e25"' "$arges" creature x.off --jitter 1e25
expect 2 '--vertices wants an integer in \[100, 500000\], not "99999999"' \
  "$arges" creature x.off --vertices 99999999
expect 2 '--bend wants a number in \[-2, 2\], not "1e308"' "$arges" creature x.off --bend 1e308
expect 2 '--limbs wants an integer in \[0, 8\], not "9"' "$arges" creature x.off --limbs 9
[[ ! -e x.off ]] || fail "creature wrote a file for options it refused"

# The attribute options: recorded in a database, so refused before any mesh is indexed.
for bad in spheres=0 spheres=100000 grid=1000000 bandwidth=0 outer_radius=-1 spheres=1.5; do
  expect 2 "^arges index: --attribute-options \"$bad\": .*${bad%%=*}=" \
    "$arges" index labels.tsv -o bad.arges --attributes crsp --attribute-options "$bad"
  [[ ! -e bad.arges ]] || fail "index --attribute-options $bad wrote a database"
done
expect 2 'grid=10 is below bandwidth=20' \
  "$arges" index labels.tsv -o bad.arges --attributes crsp --attribute-options "bandwidth=20 grid=10"

# A database whose recorded parameters are out of range, or whose attributes are NaN or
# infinite, with its checksum made valid again: refused naming the file (and the object).
"$arges" index labels.tsv -o db.arges --attributes crsp >/dev/null 2>&1 || fail "index"
"$arges" query db.arges c1.off >/dev/null || fail "query of a good database"
# patch IN OUT PYTHON-EXPR: OUT is IN with `body` (its bytes before the checksum) changed by
# the expression, and the FNV-1a checksum written anew.
patch() {
  /usr/bin/python3 - "$1" "$2" "$3" <<'EOF'
import struct, sys
data = open(sys.argv[1], "rb").read()
body = bytearray(data[:-8])
exec(sys.argv[3])
h = 14695981039346656037
for b in body:
    h = ((h ^ b) * 1099511628211) % 2**64
open(sys.argv[2], "wb").write(bytes(body) + struct.pack("<Q", h))
EOF
}
patch db.arges spheres0.arges 'i = body.find(b"spheres=24"); body[i:i+10] = b"spheres=00"'
expect 1 '^arges query: spheres0.arges: the recorded attribute parameters: .*spheres=0 is out of range \[1, 64\]' \
  "$arges" query spheres0.arges c1.off
expect 1 '^arges eval: spheres0.arges: the recorded attribute parameters: .*spheres=0' \
  "$arges" eval spheres0.arges
# The first attribute value of the second object: after its name "c2.off" and class "three",
# its ordinal (8 bytes) and its mesh's fingerprint (17, database_file.hpp), then its ARG: the
# node count (4), the first unary attribute's length (4) and values.
nan_at='i = body.find(b"c2.off") + len(b"c2.off"); i = body.find(b"three", i) + len(b"three") + 8 + 17 + 4 + 4'
patch db.arges nan.arges "$nan_at; body[i:i+8] = struct.pack('<d', float('nan'))"
expect 1 '^arges query: nan.arges: object 1 \("c2.off"\): ARG: attribute value 0 is NaN' \
  "$arges" query nan.arges c1.off
patch db.arges inf.arges "$nan_at; body[i:i+8] = struct.pack('<d', float('inf'))"
expect 1 'inf.arges: object 1 \("c2.off"\): ARG: attribute value 0 is infinite' \
  "$arges" eval inf.arges
# Every command's --threads.
expect 2 '--threads wants an integer in \[1, 1024\], not "99999999"' \
  "$arges" query db.arges c1.off --threads 99999999
expect 2 '--threads wants an integer in \[1, 1024\], not "0"' "$arges" eval db.arges --threads 0
# The fusion's weight, in the range global_fusion declares.
expect 2 '^arges index: --global-weight wants a number in \[0, 1000000\], not "2e6"' \
  "$arges" index labels.tsv -o w.arges --global-weight 2e6
expect 2 '^arges eval: --fuse-weight wants a number in \[0, 1000000\], not "1e300"' \
  "$arges" eval db.arges --fuse-weight 0,1e300
# A count bounded below only says so.
expect 2 '^arges query: -k wants an integer >= 1, not "0"' "$arges" query db.arges c1.off -k 0
echo "cli ranges test: ok"
