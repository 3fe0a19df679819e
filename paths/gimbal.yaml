# gimbal.yaml: the classic Euler failure. The camera hangs 3.2 m above the
# gallery's axis markers and tilts DOWN over the nadir: from pitch 60 degrees
# below the horizon looking north (+z), on past straight down, to pitch 120,
# looking south and upside down. (In POV-Ray's left-handed frame a positive
# rotation about +x turns +z towards -y, so a positive YXZ pitch looks down.)
# Pitch 120 is not a canonical Euler triple: the second key is written as its
# canonical equivalent (180, 60, 180).
# squad (like slerp) tilts straight over the markers: the blue +z arrow leaves
# at the top of the frame, the white origin ball passes through the centre
# (frame 24: straight down, north at the top of the image), the grey -z stub
# comes in at the bottom. `--orientation euler` interpolates each channel:
# yaw and roll both spin through 180 degrees while the pitch stays at 60, so
# the view never looks straight down; it circles 30 degrees off the nadir
# through the east, and at frame 24 the markers sit at the left edge with the
# floor east of them (the red +x arrow's side) in the middle of the frame.
fps: 24
size: [320, 240]
scene: ../scenes/gallery.pov
interpolation:
  orientation: squad
  euler_order: YXZ
keys:
  - time: 0
    position: [0, 3.2, 0]
    euler: {order: YXZ, degrees: [0, 60, 0]}
  - time: 2
    position: [0, 3.2, 0]
    euler: {order: YXZ, degrees: [180, 60, 180]}
