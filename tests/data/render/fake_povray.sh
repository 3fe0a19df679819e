#!/bin/sh
# A stand-in for povray in the runner tests that need no real renderer.
# FAKE_POVRAY_MODE (from the environment) says what to do:
#   crash-once  die by SIGSEGV the first time (marker file), then succeed
#   crash       always die by SIGSEGV
#   fail-once   exit 1 with no error message the first time, then succeed
#   fail        always exit 1, with no error message
#   hang        write half a frame to +O, then sleep (for timeouts and SIGTERM)
#   hang-with-state  the same, and a render-state file beside it, as POV-Ray
#               writes one (+O's name with .pov-state)
#   fail-with-state  write the render-state file, then fail as `fail` does
#   hang-after-first  frame_0000 succeeds, the other frames hang
#   slow-stop   writes nothing and sleeps, ignoring SIGTERM for 1 s: on SIGTERM
#               it exits a second later; touches $FAKE_POVRAY_MARKER.ready-<frame>
#               once its trap is set
#   hold-open   open +O at once (as povray does), then wait until the file
#               $FAKE_POVRAY_RELEASE exists (up to 20 s) and write the image
#               through that descriptor: a run that deletes the temporary
#               meanwhile loses the frame, as it would povray's
#   linger      like povray, stay alive after writing the image: frame_0000
#               waits (up to 10 s) until frame_0001 has started, and says
#               in its log whether it saw that
# Success copies $FAKE_POVRAY_IMAGE to the +O file. A chunk (+KFI0 +KFF<n-1>,
# +I a driver scene that #includes each frame's scene, as the runner writes
# it) is POV-Ray's animation loop: the n frames in order, each frame's image
# +O's name with the frame's index before the extension (padded to the digits
# of n-1); the modes act per process, and hang-after-first per frame.
# `--version`, as flypath asks to identify povray: answer, render nothing.
if [ "$1" = --version ]; then echo "POV-Ray 3.7 stand-in (tests/data/render/fake_povray.sh)" >&2; exit 0; fi
out=""
scene=""
last=""
for arg in "$@"; do
  case "$arg" in +O*) out="${arg#+O}" ;; +I*) scene="${arg#+I}" ;; +KFF*) last="${arg#+KFF}" ;; esac
done
echo "fake povray $*"
: > "$FAKE_POVRAY_MARKER.started-$(basename "$scene" .pov)"
case "$FAKE_POVRAY_MODE" in
  crash-once)
    if [ ! -e "$FAKE_POVRAY_MARKER" ]; then : > "$FAKE_POVRAY_MARKER"; kill -SEGV $$; fi ;;
  crash) kill -SEGV $$ ;;
  fail-once)
    if [ ! -e "$FAKE_POVRAY_MARKER" ]; then : > "$FAKE_POVRAY_MARKER"; echo "fake povray gives up"; exit 1; fi ;;
  fail) echo "fake povray gives up"; exit 1 ;;
  hang) printf 'partial' > "$out"; exec sleep 30 ;;
  hang-with-state)
    printf 'partial' > "$out"; printf 'state' > "${out%.png}.pov-state"; exec sleep 30 ;;
  fail-with-state)
    printf 'state' > "${out%.png}.pov-state"; echo "fake povray gives up"; exit 1 ;;
  slow-stop)
    trap 'sleep 1; exit 143' TERM
    : > "$FAKE_POVRAY_MARKER.ready-$(basename "$scene" .pov)"
    # Short sleeps: a SIGTERM that lands in a forked `sleep` before its exec
    # is lost there, and the shell runs its trap only after that sleep ends.
    i=0
    while [ $i -lt 300 ]; do sleep 0.1; i=$((i + 1)); done
    exit 1 ;;
  hold-open)
    exec 3>"$out"
    i=0
    while [ ! -e "$FAKE_POVRAY_RELEASE" ] && [ $i -lt 400 ]; do sleep 0.05; i=$((i + 1)); done
    cat "$FAKE_POVRAY_IMAGE" >&3
    exit 0 ;;
  hang-after-first)
    [ -n "$last" ] || case "$scene" in *frame_0000.pov) ;; *) printf 'partial' > "$out"; exec sleep 30 ;; esac ;;
esac
if [ -n "$last" ]; then
  k=0
  for frame in $(grep -o 'pov/[^"]*\.pov' "$scene"); do
    image="${out%.png}$(printf "%0${#last}d" "$k").png"
    : > "$FAKE_POVRAY_MARKER.started-$(basename "$frame" .pov)"
    case "$FAKE_POVRAY_MODE:$frame" in
      hang-after-first:*frame_0000.pov) cp "$FAKE_POVRAY_IMAGE" "$image" ;;
      hang-after-first:*) printf 'partial' > "$image"; exec sleep 30 ;;
      *) cp "$FAKE_POVRAY_IMAGE" "$image" ;;
    esac
    k=$((k + 1))
  done
  exit 0
fi
cp "$FAKE_POVRAY_IMAGE" "$out"
if [ "$FAKE_POVRAY_MODE" = linger ]; then
  case "$scene" in *frame_0000.pov)
    i=0
    while [ ! -e "$FAKE_POVRAY_MARKER.started-frame_0001" ] && [ $i -lt 200 ]; do
      sleep 0.05; i=$((i + 1))
    done
    if [ -e "$FAKE_POVRAY_MARKER.started-frame_0001" ]; then
      echo "saw frame_0001 start while shutting down"
    else
      echo "frame_0001 did not start while this one was shutting down"
    fi ;;
  esac
fi
