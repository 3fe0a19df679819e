#!/bin/sh
# A stand-in for ffmpeg that never finishes (the assemble interrupt tests):
# it reads its input to the end, writes a partial file where the real one
# would write its output (the last argument), then sleeps.
for arg in "$@"; do last=$arg; done
cat >/dev/null
printf 'partial' > "$last"
: > "$FAKE_FFMPEG_MARKER"
exec sleep 30
