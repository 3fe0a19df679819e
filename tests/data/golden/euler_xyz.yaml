# Golden test data: two keys written as extrinsic xyz Euler angles (POV-Ray's
# `rotate <x, y, z>`), all three angles non-zero, over the gallery. The golden
# tests render each key with flypath and with POV-Ray's own
# `camera { ... rotate <x, y, z> translate <position> }` and expect the same image.
fps: 24
size: [96, 72]
scene: ../../../scenes/gallery.pov
keys:
  - time: 0                      # south-east, looking north-west and down, rolled
    position: [2.5, 1.8, -6.5]
    euler: {order: xyz, degrees: [14, -28, 9]}
    fov: 58
  - time: 1                      # north-west, looking back south-east and up, rolled the other way
    position: [-3.0, 1.2, 5.5]
    euler: {order: xyz, degrees: [-12, 143, -17]}
    fov: 66
