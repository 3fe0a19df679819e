# Golden test data for orientation: follow with bank (issue 23): a quarter circle of
# radius 5 round the axis markers at 5 units/s, looking 0.6 s ahead, banked as a
# coordinated turn (F = 1: atan(5 / 9.81) = 27 degrees), keys without orientation.
fps: 24
size: [96, 72]
scene: ../../../scenes/gallery.pov
interpolation: {orientation: follow, speed: constant}
follow: {look_ahead: 0.6, bank: 1}
keys:
  - {time: 0, position: [0, 1.7, -5]}
  - {time: 0.5236, position: [-2.5, 1.7, -4.3301]}
  - {time: 1.0472, position: [-4.3301, 1.7, -2.5]}
  - {time: 1.5708, position: [-5, 1.7, 0]}
  - {time: 2.0944, position: [-4.3301, 1.7, 2.5]}
