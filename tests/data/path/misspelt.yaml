# Two mistakes: key 0's 'lookat' (meant look_at) and an Euler order 'ypr'.
# check reports the unknown field, not first that key 0 has no orientation.
keys:
  - time: 0
    position: [0, 0, 0]
    lookat: [0, 0, 1]
  - time: 1
    position: [0, 0, 1]
    euler: {order: ypr, degrees: [0, 0, 0]}
