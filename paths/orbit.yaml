# orbit.yaml: one turn around the city at 80 m radius and 36 m height, always
# looking at the compass rose (look_at keys every 45 degrees). The camera
# starts south of the city looking north (blue dome ahead), then passes east
# (looking west at the green pyramid), north (looking south at the yellow
# gate) and west (looking east at the red mast), counter-clockwise on a map.
# The first and last keys are the same pose and the path is closed, so the clip
# loops without a hitch: velocity and turn rate match at the seam.
fps: 24
closed: true
size: [320, 240]
scene: ../scenes/city.pov
interpolation:
  orientation: squad
  position: centripetal
keys:
  - time: 0
    position: [0, 36, -80]
    look_at: [0, 8, 0]
  - time: 1
    position: [56.57, 36, -56.57]
    look_at: [0, 8, 0]
  - time: 2
    position: [80, 36, 0]
    look_at: [0, 8, 0]
  - time: 3
    position: [56.57, 36, 56.57]
    look_at: [0, 8, 0]
  - time: 4
    position: [0, 36, 80]
    look_at: [0, 8, 0]
  - time: 5
    position: [-56.57, 36, 56.57]
    look_at: [0, 8, 0]
  - time: 6
    position: [-80, 36, 0]
    look_at: [0, 8, 0]
  - time: 7
    position: [-56.57, 36, -56.57]
    look_at: [0, 8, 0]
  - time: 8
    position: [0, 36, -80]
    look_at: [0, 8, 0]
