frame: broken
slots:
  a: [1, 2
  b: 3
