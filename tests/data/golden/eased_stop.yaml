# Golden test data for easing (issue 23): the camera pans 60 degrees to the right while
# stepping forward and comes to rest at key 1 (ease: 1), then tilts up. With the ease, at
# frame 18 (u = 0.75 of the first segment) the warp h(u) = -u^3 + u^2 + u has covered
# 0.890625 of the segment, where the uneased camera has covered 0.75: the two cameras
# are 6.9 degrees apart there (the golden test prints the figure), and the uneased
# one must fail against the pinned eased frame.
fps: 24
size: [96, 72]
scene: ../../../scenes/gallery.pov
keys:
  - time: 0
    position: [0, 1.7, -5]
    euler: {order: YXZ, degrees: [0, 0, 0]}
  - time: 1
    position: [0.5, 1.7, -4]
    euler: {order: YXZ, degrees: [60, 0, 0]}
    ease: 1
  - time: 2
    position: [0.5, 1.9, -3.5]
    euler: {order: YXZ, degrees: [60, -30, 0]}
