# expect: :6:12: paddles[1].label: 'Knee Pad' is not a label
paddles:
  - {link: thigh, distance: 0.2}
  - link: shank
    distance: 0.198
    label: Knee Pad
