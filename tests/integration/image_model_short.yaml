# The paper's dynamic world, four steps long (11 instants), both cameras on the image model
# (rendered AprilTags, detected and triangulated): run_image_model_dds_matches_inproc.
name: image_model_short
walk: {steps: 4}
cameras:
  wide: {model: image, distortion: [-0.15, 0.03, 0.0005, -0.0005, 0.0]}
  tele: {model: image}
landmarks:
  - {id: 1, position: [1.0, 4.0, 0.5]}
  - {id: 2, position: [2.0, -2.0, 0.5]}
  - {id: 3, position: [6.0, 4.0, 0.5]}
  - {id: 4, position: [7.0, -2.0, 0.5]}
objects:
  - {id: 100, position: [5.5, 4.0, 0.5], velocity_per_step: [-0.03, 0.0, 0.0]}
