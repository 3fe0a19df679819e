# broken.pov (a syntax error at line 5) over 12 frames: every frame fails alike,
# so the run stops after the first 3 unless --keep-going (tests/cli_failure_test.sh).
fps: 24
size: [32, 24]
scene: broken.pov
keys:
  - frame: 0
    position: [0, 1, -6]
    look_at: [0, 0, 0]
  - frame: 11
    position: [1, 1, -6]
    look_at: [0, 0, 0]
