#!/usr/bin/env bash
# cli.concurrent: outputs that several processes, planted symlinks and other people's files share.
#  - 20 pairs of grouped bakes (their finished models on disk) to one -o, the second started while
#    the first runs: each bake either writes a correct pack (byte for byte one of the two
#    one-process bakes) or is refused in one line naming the other writer; never a mixed pack.
#  - a symlink planted at the old fixed spill name and at the lock file: the victim is untouched.
#  - the stale-temporary sweep leaves a user's dot-file, another boot's temporary and a live
#    temporary of another pid namespace (its lock held) alone, and removes a dead one.
#
#   tests/cli/cli_concurrent.sh NOC FONT SCRATCH
set -euo pipefail
fail() { echo "cli.concurrent: FAIL: $*" >&2; exit 1; }
[ $# -eq 3 ] || { echo "usage: $0 NOC FONT SCRATCH" >&2; exit 2; }
NOC=$1 FONT=$2 S=$3
rm -rf "$S"
mkdir -p "$S"
bake=(bake "$FONT" --group 2 --iterations 40 --batch 256 --hidden 16 --samples 2048,1024
  --no-error-report)

# The references: each glyph set baked alone (bakes are deterministic).
"$NOC" "${bake[@]}" --chars A-F -o "$S/ref-upper.nocpack" > /dev/null
"$NOC" "${bake[@]}" --chars a-f -o "$S/ref-lower.nocpack" > /dev/null

refused=0 written=0
for i in $(seq 20); do
  rm -f "$S/same.nocpack"
  "$NOC" "${bake[@]}" --chars A-F -o "$S/same.nocpack" > "$S/a.out" 2> "$S/a.err" &
  a=$!
  # The second starts once the first holds the output (or has already finished).
  for _ in $(seq 200); do
    [ -e "$S/.same.nocpack.noclock" ] && break
    kill -0 $a 2> /dev/null || break
    sleep 0.05
  done
  rc_b=0
  "$NOC" "${bake[@]}" --chars a-f -o "$S/same.nocpack" > "$S/b.out" 2> "$S/b.err" || rc_b=$?
  rc_a=0
  wait $a || rc_a=$?
  for who in a b; do
    rc_var=rc_$who
    if [ "${!rc_var}" != 0 ]; then
      [ "$(wc -l < "$S/$who.err")" = 1 ] \
        && grep -q "another noc process is writing this output" "$S/$who.err" \
        || fail "pair $i: bake $who exited ${!rc_var} with: $(cat "$S/$who.err")"
      refused=$((refused + 1))
    else
      written=$((written + 1))
    fi
  done
  [ -f "$S/same.nocpack" ] || fail "pair $i: no pack written"
  if cmp -s "$S/same.nocpack" "$S/ref-upper.nocpack"; then
    [ $rc_a = 0 ] || fail "pair $i: the upper-case pack, but its bake was refused"
  elif cmp -s "$S/same.nocpack" "$S/ref-lower.nocpack"; then
    [ $rc_b = 0 ] || fail "pair $i: the lower-case pack, but its bake was refused"
  else
    fail "pair $i: the pack is neither bake's (a mixed pack)"
  fi
  left=$(find "$S" -name '.*' | wc -l)
  [ "$left" = 0 ] || fail "pair $i: left $(find "$S" -name '.*')"
done
[ $refused -ge 1 ] || fail "no second bake ever ran while the first held the output"
echo "cli.concurrent: 20 pairs: $written packs written, each a correct one; $refused bakes refused"

# Symlinks planted where noc once wrote (the spill's old fixed name) or locks now.
echo "precious" > "$S/victim.txt"
ln -s "$S/victim.txt" "$S/out.nocpack.models.tmp"
"$NOC" "${bake[@]}" --chars a-d -o "$S/out.nocpack" > /dev/null
[ "$(cat "$S/victim.txt")" = precious ] || fail "a symlink at OUT.models.tmp was written through"
cmp -s <(head -c 4 "$S/out.nocpack") <(head -c 4 "$S/ref-lower.nocpack") || fail "no pack written"
rm -f "$S/out.nocpack"
ln -s "$S/victim.txt" "$S/.out.nocpack.noclock"
rc=0
"$NOC" "${bake[@]}" --chars a-d -o "$S/out.nocpack" > /dev/null 2> "$S/link.err" || rc=$?
[ $rc != 0 ] && grep -q "lock file" "$S/link.err" || fail "a symlinked lock file: exit $rc"
[ "$(cat "$S/victim.txt")" = precious ] || fail "a symlink at the lock file was written through"
[ ! -e "$S/out.nocpack" ] || fail "a pack was written past a symlinked lock file"

# The sweep, through a plain render into a folder that holds others' files.
D=$S/shared
mkdir -p "$D"
boot=$(tr -d '-' < /proc/sys/kernel/random/boot_id | cut -c1-8)
other_boot=$([ "${boot:0:1}" = f ] && echo eeeeeeee || echo ffffffff)
old() { echo "$2" > "$D/$1"; touch -d '1 minute ago' "$D/$1"; }
old ".notes.tmp99999-1.txt" "a user's notes"
old ".frame.$boot-999999-0.noctmp.png" "dead"
old ".frame.$boot-7-0.noctmp.png" "alive in another namespace"
old ".frame.$other_boot-999999-0.noctmp.png" "another boot's"
# Its owner holds the lock: this shell stands in for a noc process of another pid namespace.
exec 8< "$D/.frame.$boot-7-0.noctmp.png"
flock -n 8 || fail "cannot lock the stand-in temporary"
"$NOC" render "$S/ref-lower.nocpack" --text abc -o "$D/frame.png" > /dev/null
exec 8<&-
[ -f "$D/frame.png" ] || fail "the render wrote nothing"
[ -e "$D/.notes.tmp99999-1.txt" ] || fail "the sweep removed a user's dot-file"
[ -e "$D/.frame.$boot-7-0.noctmp.png" ] || fail "the sweep removed a live temporary"
[ -e "$D/.frame.$other_boot-999999-0.noctmp.png" ] || fail "the sweep removed another boot's"
[ ! -e "$D/.frame.$boot-999999-0.noctmp.png" ] || fail "the sweep left a dead temporary"
echo "cli.concurrent: passed"
