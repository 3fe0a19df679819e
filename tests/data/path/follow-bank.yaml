# orientation: follow with look-ahead, a bank, roll and shake (issue 23); keys without
# orientation.
fps: 24
interpolation: {orientation: follow, speed: constant}
follow: {look_ahead: 0.2, bank: 1, max_bank: 40}
shake: {rotation: 0.5, position: 0.02, frequency: 3, seed: 11}
keys:
  - {time: 0, position: [0, 1, 0]}
  - {time: 2, position: [10, 1, 0], roll: 5}
  - {time: 4, position: [15, 1, 5], shake: 0.5}
  - {time: 6, position: [15, 1, 15]}
