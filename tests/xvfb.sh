# Sourced by the tests that need a real X server (viewer_xvfb.sh,
# check_thesis.sh): start_xvfb FIRST LAST LOG starts Xvfb on the first
# free display numbered FIRST..LAST, logging to LOG, sets DISPLAY and XPID,
# and waits until the server answers.
start_xvfb() {
  local d disp=""
  for d in $(seq "$1" "$2"); do
    if [ ! -e /tmp/.X11-unix/X$d ] && [ ! -e /tmp/.X$d-lock ]; then disp=:$d; break; fi
  done
  Xvfb "$disp" -screen 0 1024x768x24 -nolisten tcp >"$3" 2>&1 &
  XPID=$!
  export DISPLAY=$disp
  for _ in $(seq 100); do xdotool getdisplaygeometry >/dev/null 2>&1 && break; sleep 0.1; done
}
