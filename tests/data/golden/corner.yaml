# Golden test data: three keys with a corner at the middle one, where squad
# and slerp part. The camera stands 4 m south of the axis markers at eye
# height and turns without moving: a pan of 60 degrees to the right (east),
# then a tilt of 50 degrees up. slerp pans, stops turning sideways at the
# key and tilts. squad rounds the corner: it passes the middle key already
# tilting up, so mid-pan (frame 12) it looks 3.2 degrees down and 33.7
# degrees right, where slerp looks level and 30 degrees right (4.96 degrees
# apart). At the keys (frames 0, 24, 48) they agree.
fps: 24
size: [96, 72]
scene: ../../../scenes/gallery.pov
keys:
  - time: 0
    position: [0, 1.7, -4]
    euler: {order: YXZ, degrees: [0, 0, 0]}
  - time: 1
    position: [0, 1.7, -4]
    euler: {order: YXZ, degrees: [60, 0, 0]}
  - time: 2
    position: [0, 1.7, -4]
    euler: {order: YXZ, degrees: [60, -50, 0]}
