#!/bin/sh
# Runs a command under its own X server: Xvfb picks a free display itself (-displayfd, so that
# servers started side by side never race for one), the script waits until it accepts
# connections (xdpyinfo, up to 20 s), runs the command with DISPLAY set, stops the server and
# exits with the command's status. (xvfb-run -a raced when several ran at once.) -noreset: by
# default the server resets when its last client leaves, and a client connecting during the reset
# is refused ("bad X server connection"), which pvbatch's ranks, each opening and closing
# connections, ran into now and then.
#   [TFWB_XVFB_SCREEN=WIDTHxHEIGHTxDEPTH] with_xvfb.sh COMMAND [ARG...]   (default 1024x768x24)
if ! command -v Xvfb >/dev/null 2>&1; then echo "with_xvfb.sh: no Xvfb (apt-get install xvfb)" >&2; exit 2; fi
number=$(mktemp)
Xvfb -displayfd 3 -screen 0 "${TFWB_XVFB_SCREEN:-1024x768x24}" -nolisten tcp -noreset 3>"$number" >/dev/null 2>&1 &
server=$!
tries=0
while [ $tries -lt 200 ]; do
  display=$(cat "$number")
  if [ -n "$display" ] && xdpyinfo -display ":$display" >/dev/null 2>&1; then
    rm -f "$number"
    DISPLAY=":$display" "$@"
    status=$?
    kill $server 2>/dev/null
    wait $server 2>/dev/null
    exit $status
  fi
  if ! kill -0 $server 2>/dev/null; then break; fi
  sleep 0.1
  tries=$((tries + 1))
done
rm -f "$number"
kill $server 2>/dev/null
wait $server 2>/dev/null
echo "with_xvfb.sh: no X server could be started" >&2
exit 2
