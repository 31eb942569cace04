#!/bin/sh
# with_window_manager.sh OPENBOX COMMAND [ARGS...]
# Runs COMMAND on the current X display with openbox managing its windows, so that iconify and
# restore really happen (a bare Xvfb has no window manager and ignores both). COMMAND starts once
# openbox is up, with SKITTER_TEST_WINDOW_MANAGER=1 in its environment; its exit status is ours.
set -eu
openbox=$1
shift
ready=$(mktemp -d)/openbox-ready
"$openbox" --startup "touch $ready" >/dev/null 2>&1 &
wm=$!
tries=0
while [ ! -e "$ready" ]; do
  tries=$((tries + 1))
  if [ "$tries" -gt 100 ] || ! kill -0 "$wm" 2>/dev/null; then
    echo "with_window_manager.sh: openbox did not start within 10 s" >&2
    kill "$wm" 2>/dev/null || true
    exit 1
  fi
  sleep 0.1
done
rm -rf "$(dirname "$ready")"
status=0
SKITTER_TEST_WINDOW_MANAGER=1 "$@" || status=$?
kill "$wm" 2>/dev/null || true
wait "$wm" 2>/dev/null || true
exit "$status"
