# viewplan image: every service executable of one DDS vendor, on Debian 12.
#
#   podman build -f docker/Dockerfile --build-arg VIEWPLAN_DDS=cyclonedds -t viewplan:cyclonedds .
#   (docker build works the same)
#
# The default is self-contained, two stages: "build" has the -dev packages and compiles the
# executables of the image, those CMake lists in /build/image_executables.txt (`viewplan`,
# every service's, the latency probe; no tests); the final stage is "runtime" (only the
# libraries the executables link, an unprivileged user) with those executables and the
# scenarios. No secrets are baked in: DDS configuration and scenarios come from mounts
# (deploy/docker-compose.yml).
#
# A second target, "prebuilt", puts executables built elsewhere on the same runtime: the
# build context is then a folder holding bin/ (those executables, built on Debian 12 for
# the same vendor) and scenarios/. The compose test uses it to run the very executables CI
# has just built and tested (tests/compose/compose_smoke.sh):
#
#   podman build -f docker/Dockerfile --target prebuilt --build-arg VIEWPLAN_DDS=fastdds \
#     -t viewplan:fastdds CONTEXT_WITH_BIN_AND_SCENARIOS
ARG VIEWPLAN_DDS=cyclonedds

# ---------------------------------------------------------------- runtime: libraries, user
FROM docker.io/library/debian:bookworm AS runtime
ARG VIEWPLAN_DDS
RUN set -eux; \
    case "$VIEWPLAN_DDS" in \
      cyclonedds) vendor="libddsc0debian" ;; \
      fastdds) vendor="libfastrtps2.9 libfastcdr1" ;; \
      *) echo "VIEWPLAN_DDS must be cyclonedds or fastdds, not '$VIEWPLAN_DDS'" >&2; exit 1 ;; \
    esac; \
    apt-get update; \
    DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      $vendor libyaml-cpp0.7 \
      libopencv-core406 libopencv-imgproc406 libopencv-calib3d406 libapriltag3 libpng16-16; \
    rm -rf /var/lib/apt/lists/*; \
    useradd --create-home --uid 10001 viewplan
ENV PATH=/opt/viewplan/bin:$PATH \
    VIEWPLAN_DDS=$VIEWPLAN_DDS
WORKDIR /home/viewplan
LABEL org.opencontainers.image.title="viewplan ($VIEWPLAN_DDS)" \
      org.opencontainers.image.description="viewplan services: world, cameras, estimator, planners, assigner, recorder, supervisor"
CMD ["viewplan", "--help"]

# ---------------------------------------------------------------- build: compiles them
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
COPY cli cli
COPY tools tools
COPY bench bench
COPY scenarios scenarios
RUN cmake -S . -B /build -G Ninja -DCMAKE_BUILD_TYPE=Release -DVIEWPLAN_DDS="$VIEWPLAN_DDS" \
      -DVIEWPLAN_BUILD_TESTS=OFF -DVIEWPLAN_VIDEOIO=OFF \
 && cmake --build /build -j2 --target $(cat /build/image_executables.txt) \
 && mkdir /out \
 && for exe in $(cat /build/image_executables.txt); do cp "/build/bin/$exe" /out/; done

# ---------------------------------------------------------------- prebuilt: from the context
FROM runtime AS prebuilt
COPY bin/ /opt/viewplan/bin/
COPY scenarios/ /opt/viewplan/scenarios/
USER viewplan

# ---------------------------------------------------------------- the default: built here
FROM runtime
COPY --from=build /out/ /opt/viewplan/bin/
COPY --from=build /src/scenarios/ /opt/viewplan/scenarios/
USER viewplan
