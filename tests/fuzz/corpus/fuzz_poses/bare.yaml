- pose: 0 0 -0.2 1 0 0 0
  joints: {f1_proximal: 0.1}
- pose: [0, 0, -0.25, 1, 0, 0, 0]
  approach: [0, 0, 1]
