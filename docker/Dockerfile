# viewplan image: every service executable of one DDS vendor, on Debian 12.
#
#   podman build -f docker/Dockerfile --build-arg VIEWPLAN_DDS=cyclonedds -t viewplan:cyclonedds .
#   (docker build works the same)
#
# Two stages: "build" has the -dev packages and compiles the project (no tests); the
# runtime stage has only the libraries the executables link and the executables, and
# runs as an unprivileged user. No secrets are baked in: DDS configuration and scenarios
# come from mounts (deploy/docker-compose.yml).
ARG VIEWPLAN_DDS=cyclonedds

FROM docker.io/library/debian:bookworm AS build
ARG VIEWPLAN_DDS
RUN set -eux; \
    case "$VIEWPLAN_DDS" in \
      cyclonedds) vendor="cyclonedds-dev cyclonedds-tools" ;; \
      fastdds) vendor="libfastrtps-dev libfastcdr-dev fastddsgen" ;; \
      *) echo "VIEWPLAN_DDS must be cyclonedds or fastdds, not '$VIEWPLAN_DDS'" >&2; exit 1 ;; \
    esac; \
    apt-get update; \
    DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      build-essential cmake ninja-build python3 pkg-config $vendor \
      libeigen3-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libbenchmark-dev \
      libopencv-core-dev libopencv-imgproc-dev libopencv-calib3d-dev libapriltag-dev libpng-dev; \
    rm -rf /var/lib/apt/lists/*
WORKDIR /src
COPY CMakeLists.txt ./
COPY cmake cmake
COPY idl idl
COPY common common
COPY transport transport
COPY mcap mcap
COPY imaging imaging
COPY services services
COPY tools tools
COPY bench bench
COPY scenarios scenarios
RUN cmake -S . -B /build -G Ninja -DCMAKE_BUILD_TYPE=Release -DVIEWPLAN_DDS="$VIEWPLAN_DDS" \
      -DVIEWPLAN_BUILD_TESTS=OFF -DVIEWPLAN_VIDEOIO=OFF \
 && cmake --build /build -j2 --target viewplan viewplan_world viewplan_camera \
      viewplan_estimator viewplan_planner viewplan_recorder viewplan_latency_probe \
 && rm -f /build/bin/viewplan_figures.py

FROM docker.io/library/debian:bookworm
ARG VIEWPLAN_DDS
RUN set -eux; \
    case "$VIEWPLAN_DDS" in \
      cyclonedds) vendor="libddsc0debian" ;; \
      fastdds) vendor="libfastrtps2.9 libfastcdr1" ;; \
    esac; \
    apt-get update; \
    DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      $vendor libyaml-cpp0.7 \
      libopencv-core406 libopencv-imgproc406 libopencv-calib3d406 libapriltag3 libpng16-16; \
    rm -rf /var/lib/apt/lists/*; \
    useradd --create-home --uid 10001 viewplan
COPY --from=build /build/bin/ /opt/viewplan/bin/
COPY --from=build /src/scenarios/ /opt/viewplan/scenarios/
ENV PATH=/opt/viewplan/bin:$PATH \
    VIEWPLAN_DDS=$VIEWPLAN_DDS
USER viewplan
WORKDIR /home/viewplan
LABEL org.opencontainers.image.title="viewplan ($VIEWPLAN_DDS)" \
      org.opencontainers.image.description="viewplan services: world, cameras, estimator, planners, recorder, supervisor"
CMD ["viewplan", "--help"]
