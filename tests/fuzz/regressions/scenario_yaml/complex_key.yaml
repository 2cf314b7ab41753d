name: complex_key
? - {id: 2}
: 1
landmarks:
  - {id: 1, position: [1.0, 4.0, 0.5]}
