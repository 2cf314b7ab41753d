# The paper's dynamic scene with the filters started at a draw of their priors
# (filter.initial_error: sampled) and short camera ranges, so that landmarks are held out of
# the filter at their drawn priors: its DDS run must equal its in-process one (the estimator
# and the recorder each draw the priors from the run's seed). A test scene, not the paper's.
name: sampled_initial_error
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
    max_range: 2.0               # short: landmarks wait out of the filter at their drawn priors
  tele:
    aperture_deg: 30             # paper
    focal_length: 0.020          # paper [m]
    pixel_pitch: 6.0e-6
    baseline: 0.20
    pixel_sigma: 0.5
    min_depth: 0.3
    max_range: 2.5
landmarks:                       # paper; z = 0.5 m is an assumption
  - {id: 1, position: [1.0, 4.0, 0.5]}
  - {id: 2, position: [2.0, -2.0, 0.5]}
  - {id: 3, position: [6.0, 4.0, 0.5]}
  - {id: 4, position: [7.0, -2.0, 0.5]}
objects:
  - {id: 100, position: [5.5, 4.0, 0.5], velocity_per_step: [-0.03, 0.0, 0.0]}  # paper
filter:
  initial_error: sampled        # the filters start at a draw of their priors (prior_means.hpp)
  robot_position_sigma: 0.02     # paper: initial variance 0.02² m²
  robot_heading_sigma_deg: 0.0   # assumption: the start heading is known
  landmark_sigma: 0.02           # assumption [m]
  object_sigma: 0.02             # paper: initial variance 0.02² m²
  object_model: random_walk      # the paper's filter
  random_walk_sigma: 0.0         # the paper's filter: objects taken as static (see the top)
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
