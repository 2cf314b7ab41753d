# DDS Security for the compose stack (docs/reliability.md): added to docker-compose.yml,
# every container takes its own identity from a profile made for it:
#
#   deploy/security/make-security.sh deploy/security/profile --layout network \
#     --path-in-config /etc/viewplan/security --owner 10001
#   podman-compose -f deploy/docker-compose.yml -f deploy/docker-compose.secure.yml up
#
# Cyclone DDS image only: Fast DDS 2.9.1's secure discovery across containers stalls
# (docs/reliability.md). VIEWPLAN_SECURITY: the profile's host folder (default
# deploy/security/profile). A planner slot with --task none makes no participant and needs
# no identity.
x-profile: &profile ${VIEWPLAN_SECURITY:-./security/profile}:/etc/viewplan/security:ro
services:
  supervisor:
    environment:
      CYCLONEDDS_URI: file:///etc/viewplan/dds/cyclonedds.xml,file:///etc/viewplan/security/cyclonedds/supervisor.xml
      FASTRTPS_DEFAULT_PROFILES_FILE: /etc/viewplan/security/fastdds/supervisor.xml
    volumes: [*profile]  # added to the stack's own
  world:
    environment:
      CYCLONEDDS_URI: file:///etc/viewplan/dds/cyclonedds.xml,file:///etc/viewplan/security/cyclonedds/world.xml
      FASTRTPS_DEFAULT_PROFILES_FILE: /etc/viewplan/security/fastdds/world.xml
    volumes: [*profile]
  camera-wide:
    environment:
      CYCLONEDDS_URI: file:///etc/viewplan/dds/cyclonedds.xml,file:///etc/viewplan/security/cyclonedds/camera-wide.xml
      FASTRTPS_DEFAULT_PROFILES_FILE: /etc/viewplan/security/fastdds/camera-wide.xml
    volumes: [*profile]
  camera-tele:
    environment:
      CYCLONEDDS_URI: file:///etc/viewplan/dds/cyclonedds.xml,file:///etc/viewplan/security/cyclonedds/camera-tele.xml
      FASTRTPS_DEFAULT_PROFILES_FILE: /etc/viewplan/security/fastdds/camera-tele.xml
    volumes: [*profile]
  estimator:
    environment:
      CYCLONEDDS_URI: file:///etc/viewplan/dds/cyclonedds.xml,file:///etc/viewplan/security/cyclonedds/estimator.xml
      FASTRTPS_DEFAULT_PROFILES_FILE: /etc/viewplan/security/fastdds/estimator.xml
    volumes: [*profile]
  planner-1:
    environment:
      CYCLONEDDS_URI: file:///etc/viewplan/dds/cyclonedds.xml,file:///etc/viewplan/security/cyclonedds/planner-${VIEWPLAN_PLANNER_1:-sl}.xml
      FASTRTPS_DEFAULT_PROFILES_FILE: /etc/viewplan/security/fastdds/planner-${VIEWPLAN_PLANNER_1:-sl}.xml
    volumes: [*profile]
  planner-2:
    environment:
      CYCLONEDDS_URI: file:///etc/viewplan/dds/cyclonedds.xml,file:///etc/viewplan/security/cyclonedds/planner-${VIEWPLAN_PLANNER_2:-ot}.xml
      FASTRTPS_DEFAULT_PROFILES_FILE: /etc/viewplan/security/fastdds/planner-${VIEWPLAN_PLANNER_2:-ot}.xml
    volumes: [*profile]
  recorder:
    environment:
      CYCLONEDDS_URI: file:///etc/viewplan/dds/cyclonedds.xml,file:///etc/viewplan/security/cyclonedds/recorder.xml
      FASTRTPS_DEFAULT_PROFILES_FILE: /etc/viewplan/security/fastdds/recorder.xml
    volumes: [*profile]  # added to the stack's own
