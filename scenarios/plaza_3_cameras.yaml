# Beyond the paper (issue 20): plaza_4_people.yaml's world, four people walking, seen by
# three cameras: the paper's wide and tele cameras at the head, and a second tele camera
# on the robot's right shoulder that turns only to the right and ahead. For strategy S4,
# which assigns the three cameras to localization and to one tracking task per person
# each instant (S1-S3 take the paper's two cameras only). Not the paper's setting: the
# filters' random walk is matched to the walkers, and the third camera, its mount and its
# limits are assumptions. Every value is written out; "paper" marks the paper's own
# values, "assumption" the ones DESIGN.md §2 fills in (docs/model.md).
name: plaza_3_cameras
walk:
  steps: 24                      # paper: 24 steps (support phases)
  step_length: 0.30              # paper [m]
  foot_separation: 0.20          # paper [m]
  start_foot: [0.0, 0.9, 0.0]    # paper: right foot at (0, 0.9) m; heading 0 rad
  start_side: right
  measurements_per_step: 3       # paper; 6 in paper_dynamic_6.yaml (Figs. 14/15)
  step_sigma_xy: 0.005           # paper: step covariance 0.005² m² in x and y
  step_sigma_theta_deg: 1.7320508  # assumption: sqrt(3) deg per step
  head_height: 1.5               # assumption [m]
cameras:
  wide:
    aperture_deg: 60             # paper
    focal_length: 0.002          # paper [m]
    pixel_pitch: 6.0e-6          # assumption [m]
    baseline: 0.20               # assumption [m]
    pixel_sigma: 0.5             # assumption [px]
    min_depth: 0.3               # assumption [m]
  tele:
    aperture_deg: 30             # paper
    focal_length: 0.020          # paper [m]
    pixel_pitch: 6.0e-6
    baseline: 0.20
    pixel_sigma: 0.5
    min_depth: 0.3
  shoulder:                      # assumption: a second tele camera, beyond the paper
    aperture_deg: 30
    focal_length: 0.020          # [m]
    pixel_pitch: 6.0e-6          # [m]
    baseline: 0.20               # [m]
    pixel_sigma: 0.5             # [px]
    min_depth: 0.3               # [m]
    mount_offset: [0.0, -0.25, -0.15]  # from the head, body frame (x ahead, y left) [m]
    pan_deg: [-150, 45]          # its own pan range: the head is in the way on the left
    tilt_deg: [-60, 30]
landmarks:                       # paper; z = 0.5 m is an assumption
  - {id: 1, position: [1.0, 4.0, 0.5]}
  - {id: 2, position: [2.0, -2.0, 0.5]}
  - {id: 3, position: [6.0, 4.0, 0.5]}
  - {id: 4, position: [7.0, -2.0, 0.5]}
objects:                         # 1 to 4 cm per step (assumption), crossing the path and along it
  - {id: 100, position: [5.5, 4.0, 0.5], velocity_per_step: [-0.03, 0.0, 0.0]}   # the paper's
  - {id: 101, position: [3.0, -2.0, 0.5], velocity_per_step: [0.0, 0.03, 0.0]}   # towards the path
  - {id: 102, position: [8.0, 3.0, 0.5], velocity_per_step: [-0.04, -0.02, 0.0]} # coming diagonally
  - {id: 103, position: [1.0, -1.5, 0.5], velocity_per_step: [0.01, 0.0, 0.0]}   # strolling alongside
filter:
  robot_position_sigma: 0.02     # paper: initial variance 0.02² m²
  robot_heading_sigma_deg: 0.0   # assumption: the start heading is known
  landmark_sigma: 0.02           # assumption [m]
  object_sigma: 0.02             # paper: initial variance 0.02² m²
  object_model: random_walk
  random_walk_sigma: 0.01        # matched to the fastest walkers: about 0.01 m per instant
  acceleration_sigma: 0.002      # constant_velocity only [m per instant²]
  object_velocity_sigma: 0.01    # constant_velocity only [m per instant]
planner:
  pan_deg: [-150, 150]           # assumption, relative to the body heading
  tilt_deg: [-60, 30]            # assumption
  resolution_deg: 1.0            # assumption
  # max_slew_deg: 30             # per instant; unlimited when left out (as the paper)
  visibility_margin_deg: 2.0     # assumption: plan with features this far inside the image
  nearest_object_hysteresis: 0.5 # assumption [m]
  task_policy: relative_gain     # S1/S2 task decision: relative_gain or alternate
  object_weighting: equal        # S4: equal or inverse_distance (docs/model.md)
  weight_distance: 3.0           # S4, inverse_distance: full weight within this [m]
  assignment_hysteresis: 0.1     # S4: keep the last assignment unless beaten by 10 %
  camera_assignment: best_gain   # S4: best_gain, or s3_wiring (an ablation)
