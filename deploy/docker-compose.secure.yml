# DDS Security for the compose stack of
#   viewplan compose --scenario scenarios/paper_dynamic.yaml --strategy S3
# (docs/reliability.md), written by the same command with --secure: added to it, every
# container takes its own identity, named as the container, from a profile made for
# it (deploy/security/make-security.sh makes those of S1-S3's services):
#
#   deploy/security/make-security.sh deploy/security/profile --layout network \
#     --path-in-config /etc/viewplan/security --owner 10001
#   podman-compose -f STACK_FILE -f THIS_FILE up
#
# Cyclone DDS image only: Fast DDS 2.9.1's secure discovery across containers stalls
# (docs/reliability.md). VIEWPLAN_SECURITY: the profile's host folder (default
# deploy/security/profile).
x-profile: &profile ${VIEWPLAN_SECURITY:-./security/profile}:/etc/viewplan/security:ro
# Each container's volumes are added to those the stack gives it.
services:
  supervisor:
    environment:
      CYCLONEDDS_URI: file:///etc/viewplan/dds/cyclonedds.xml,file:///etc/viewplan/security/cyclonedds/supervisor.xml
      FASTRTPS_DEFAULT_PROFILES_FILE: /etc/viewplan/security/fastdds/supervisor.xml
    volumes: [*profile]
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
  planner-sl:
    environment:
      CYCLONEDDS_URI: file:///etc/viewplan/dds/cyclonedds.xml,file:///etc/viewplan/security/cyclonedds/planner-sl.xml
      FASTRTPS_DEFAULT_PROFILES_FILE: /etc/viewplan/security/fastdds/planner-sl.xml
    volumes: [*profile]
  planner-ot:
    environment:
      CYCLONEDDS_URI: file:///etc/viewplan/dds/cyclonedds.xml,file:///etc/viewplan/security/cyclonedds/planner-ot.xml
      FASTRTPS_DEFAULT_PROFILES_FILE: /etc/viewplan/security/fastdds/planner-ot.xml
    volumes: [*profile]
  recorder:
    environment:
      CYCLONEDDS_URI: file:///etc/viewplan/dds/cyclonedds.xml,file:///etc/viewplan/security/cyclonedds/recorder.xml
      FASTRTPS_DEFAULT_PROFILES_FILE: /etc/viewplan/security/fastdds/recorder.xml
    volumes: [*profile]
