#!/bin/bash
# stop_bake.sh FILE NOC ARGS...: starts `NOC ARGS` (a grouped bake writing -o FILE) in the
# background, waits until its first checkpoint FILE.partial exists (polled every 10 ms, at most
# 30,000 times: bounded whatever the machine's speed; the checkpoint appears whole, by a
# rename), then kills the bake with SIGKILL: a crash part-way, with no chance to clean up.
# Exits 0 when the bake died that way with FILE.partial there and FILE not written; otherwise 1,
# saying why (a bake that finished before the kill is named: give it more groups).
set -u
file=$1
shift
"$@" >"$file.stop-log" 2>&1 &
pid=$!
for ((i = 0; i < 30000; ++i)); do
  [ -e "$file.partial" ] && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.01
done
kill -KILL "$pid" 2>/dev/null
wait "$pid"
rc=$?
if [ "$rc" -ne 137 ]; then
  if [ "$rc" -eq 0 ]; then
    echo "stop_bake.sh: the bake finished before it could be stopped"
  else
    echo "stop_bake.sh: the bake exited with $rc before it was stopped"
  fi
  cat "$file.stop-log"
  exit 1
fi
if [ ! -e "$file.partial" ] || [ -e "$file" ]; then
  echo "stop_bake.sh: the bake was stopped without a checkpoint, or after writing $file"
  cat "$file.stop-log"
  exit 1
fi
rm -f "$file.stop-log"
