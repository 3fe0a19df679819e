# flythrough.yaml: the showcase flight, the README's main job. It starts at
# the gallery's south end looking north, swings round the axis markers
# (east, north and west of them, always turning left), then turns to the
# open north end, flies out between the columns and climbs over the road,
# ending on the red-and-white lighthouse. 9 keys, unevenly timed, written in
# all four orientation forms; 10 s at 24 fps (241 frames) at 320x240.
# The Euler keys' yaw keeps counting down (-92, -245, -345) as the camera
# turns left, so even `--orientation euler` flies the same way round.
fps: 24
size: [320, 240]
scene: ../scenes/gallery.pov
interpolation:
  orientation: squad
  position: catmull-rom
  speed: keyed
keys:
  - time: 0.0                  # south end, facing north down the room
    position: [0, 1.7, -9.2]
    look_at: [0, 1.2, 0]
    fov: 60
  - time: 1.8                  # south-east of the markers, facing north-west (yaw -40, pitch 8 down)
    position: [2.8, 1.4, -3.4]
    quaternion: [0.9374, 0.0655, -0.3412, 0.0239]
  - time: 3.0                  # east of the markers, facing west at the blue panels
    position: [3.2, 1.0, 0.2]
    euler: {order: YXZ, degrees: [-92, 12, 0]}
    fov: 66
  - time: 3.8                  # north-east, looking back at the origin
    position: [2.2, 1.3, 2.6]
    look_at: [0, 0.6, 0]
  - time: 4.6                  # north of the markers, facing south at the yellow wall
    position: [0, 1.6, 3.6]
    axis_angle: {axis: [0, -1, 0], degrees: 175}
  - time: 5.8                  # west and higher, looking down east-south-east at the markers
    position: [-3.0, 2.0, 1.6]
    euler: {order: YXZ, degrees: [-245, 25, 0]}
    fov: 60
  - time: 7.0                  # turned north towards the opening, 4 degrees up
    position: [-1.2, 2.3, 6.0]
    euler: {order: YXZ, degrees: [-345, -4, 0]}
  - time: 8.2                  # through the opening, between the columns
    position: [0, 2.2, 10.15]
    look_at: [0, 2.0, 40]
    fov: 64
  - time: 10.0                 # climbing over the road, the lighthouse ahead
    position: [1.5, 6.5, 26]
    look_at: [24, 9, 70]
    fov: 56
