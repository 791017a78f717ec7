#!/bin/sh
# Runs a command under its own X server: starts Xvfb on the first free display from :50, waits
# until it accepts connections (xdpyinfo, up to 20 s), runs the command with DISPLAY set, stops
# the server and exits with the command's status. (xvfb-run -a raced when several ran at once.)
#   with_xvfb.sh COMMAND [ARG...]
if ! command -v Xvfb >/dev/null 2>&1; then echo "with_xvfb.sh: no Xvfb (apt-get install xvfb)" >&2; exit 2; fi
display=50
while [ $display -lt 150 ]; do
  if [ ! -e /tmp/.X$display-lock ] && [ ! -e /tmp/.X11-unix/X$display ]; then
    Xvfb :$display -screen 0 1024x768x24 -nolisten tcp >/dev/null 2>&1 &
    server=$!
    tries=0
    while [ $tries -lt 200 ]; do
      if ! kill -0 $server 2>/dev/null; then break; fi  # it lost the display to another: next one
      if xdpyinfo -display :$display >/dev/null 2>&1; then
        DISPLAY=:$display "$@"
        status=$?
        kill $server 2>/dev/null
        wait $server 2>/dev/null
        exit $status
      fi
      sleep 0.1
      tries=$((tries + 1))
    done
    kill $server 2>/dev/null
    wait $server 2>/dev/null
  fi
  display=$((display + 1))
done
echo "with_xvfb.sh: no X display could be started" >&2
exit 2
