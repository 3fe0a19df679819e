# wrap.yaml: Euler yaw from 350 to 10 degrees, the wrap-around trap. The
# camera stands in the gallery, 4 m south of the axis markers at eye
# height, facing north (the open end, trees and lighthouse beyond).
# squad takes the short way: a 20-degree pan from slightly left of north
# (350 = -10) to slightly right (+10), the green +y arrow drifting from
# right of centre to left of centre. `--orientation euler` uses the
# angles as written and sweeps 340 degrees the long way round, turning left:
# west wall (blue panels, "W") at frame 12, south wall (yellow, "S") at
# frame 24, east wall (red, "E") at frame 36, and back to north at frame 48.
# `flypath check` warns about the 340-degree gap on purpose: it is the trap.
fps: 24
size: [320, 240]
scene: ../scenes/gallery.pov
interpolation:
  orientation: squad
  euler_order: YXZ
keys:
  - time: 0
    position: [0, 1.7, -4]
    euler: {order: YXZ, degrees: [350, 0, 0]}
  - time: 2
    position: [0, 1.7, -4]
    euler: {order: YXZ, degrees: [10, 0, 0]}
