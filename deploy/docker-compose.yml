# One viewplan run, every service in its own container (docs/deploy.md):
# S3 on paper_dynamic.yaml, 7 services and the supervisor. Written by
#   viewplan compose --scenario scenarios/paper_dynamic.yaml --strategy S3
# edit that command, not this file.
#
#   podman build -f docker/Dockerfile --build-arg VIEWPLAN_DDS=cyclonedds -t localhost/viewplan:cyclonedds .
#   VIEWPLAN_RESULTS=$PWD/results/compose podman-compose -f THIS_FILE up
#   (docker compose -f THIS_FILE up works the same)
#
# Settings, from the environment (defaults after ":-"):
#   VIEWPLAN_DDS       cyclonedds | fastdds: which image, and so which vendor
#   VIEWPLAN_SEED, VIEWPLAN_DOMAIN
#   VIEWPLAN_SCENARIOS the host's folder that holds paper_dynamic.yaml (default: ../scenarios,
#                      from this file's folder)
#   VIEWPLAN_RESULTS   the host folder the results are written to; it must be writable
#                      by the containers' user (uid 10001)
# Another scenario or strategy has other services: write its own file with `viewplan
# compose`. The supervisor waits for every service to report READY, starts the run and
# stops it when the recorder is done; every container then exits and `up` returns. The
# supervisor's exit code is the run's (0: results complete in VIEWPLAN_RESULTS).
x-viewplan: &viewplan
  image: localhost/viewplan:${VIEWPLAN_DDS:-cyclonedds}
  environment:
    CYCLONEDDS_URI: file:///etc/viewplan/dds/cyclonedds.xml
    FASTRTPS_DEFAULT_PROFILES_FILE: /etc/viewplan/dds/fastdds.xml
    # Every service reads its run settings from VIEWPLAN_<SETTING> when not given on its
    # command line (the one field list, services/runtime/include/viewplan/services/
    # run_settings.hpp).
    VIEWPLAN_SCENARIO: /etc/viewplan/scenarios/paper_dynamic.yaml
    VIEWPLAN_STRATEGY: S3
    VIEWPLAN_SEED: ${VIEWPLAN_SEED:-1}
    VIEWPLAN_DOMAIN: ${VIEWPLAN_DOMAIN:-7}
  volumes:
    - ${VIEWPLAN_SCENARIOS:-../scenarios}:/etc/viewplan/scenarios:ro
    - ./dds:/etc/viewplan/dds:ro
  restart: "no"

services:
  supervisor:
    <<: *viewplan
    volumes:
      - ${VIEWPLAN_SCENARIOS:-../scenarios}:/etc/viewplan/scenarios:ro
      - ./dds:/etc/viewplan/dds:ro
      - ${VIEWPLAN_RESULTS:-../results/compose}:/results
    command: >-
      viewplan run --external-services --no-figures --out /results
      --scenario /etc/viewplan/scenarios/paper_dynamic.yaml
      --strategy S3 --seed ${VIEWPLAN_SEED:-1} --domain ${VIEWPLAN_DOMAIN:-7}
  world:
    <<: *viewplan
    command: viewplan_world
  camera-wide:
    <<: *viewplan
    command: viewplan_camera --name wide
  camera-tele:
    <<: *viewplan
    command: viewplan_camera --name tele
  estimator:
    <<: *viewplan
    command: viewplan_estimator
  planner-sl:
    <<: *viewplan
    command: viewplan_planner --task sl
  planner-ot:
    <<: *viewplan
    command: viewplan_planner --task ot
  recorder:
    <<: *viewplan
    volumes:
      - ${VIEWPLAN_SCENARIOS:-../scenarios}:/etc/viewplan/scenarios:ro
      - ./dds:/etc/viewplan/dds:ro
      - ${VIEWPLAN_RESULTS:-../results/compose}:/results
    command: viewplan_recorder --out /results
