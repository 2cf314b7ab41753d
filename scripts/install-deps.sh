#!/usr/bin/env bash
# Installs the Debian 12 (bookworm) packages viewplan needs to build and test, if missing.
# Safe to run again: it installs only what is not there yet.
set -euo pipefail

packages=(
  build-essential cmake ninja-build git python3 pkg-config clang-format clang-tidy procps
  ccache mold                   # test-all.sh: one compile of the vendor-neutral code, fast links
  clang-14 libclang-rt-14-dev   # scripts/fuzz.sh: libFuzzer with ASan and UBSan (tests/fuzz)
  cyclonedds-dev cyclonedds-tools                                 # Cyclone DDS 0.10, idlc, ddsperf
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools         # Fast DDS 2.9, fastddsgen 2.3
  libeigen3-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3-matplotlib python3-numpy                                # results figures
  openssl iproute2 iptables     # DDS Security profiles; the network tests' namespaces and loss
  python3-rosidl rosidl-tools rosidl-generator-c-cpp python3-ament-index  # ROS 2's IDL tooling,
  librosidl-runtime-c-cpp-dev librcutils-dev                              # Humble's 3.3.1 (tests)
  python3-yaml                                                            # the viewer configs' test
  nodejs                        # run.mcap's independent reader (tests/mcap/, npm packages below)
  libopencv-core-dev libopencv-imgproc-dev libopencv-calib3d-dev  # image mode: OpenCV 4.6,
  libapriltag-dev                                                 # and AprilTag 3.3 (issue 17);
  libpng-dev libopencv-imgcodecs-dev    # the cameras' PNGs; the tests' decoder (calib3d brings it)
  libopencv-videoio-dev   # video files and devices as camera sources (calib3d brings it too)
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
# Debian packages npm apart from nodejs; a Node.js from elsewhere (NodeSource's) brings its
# own npm and conflicts with Debian's, so npm is asked for only when there is none.
command -v npm >/dev/null || missing+=(npm)
if [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
else
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "install-deps: run as root or install sudo" >&2; exit 1; }
    sudo="sudo"
  fi
  echo "install-deps: installing ${missing[*]}"
  $sudo apt-get update -qq
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The npm packages of each test folder's package.json (exact versions), into its
# node_modules: tests/mcap's, the MCAP test's reader; tests/ros2/upstream's, ROS 2's
# upstream message definitions. Again only when one is missing or of another version.
top="$(cd "$(dirname "$0")/.." && pwd)"
for folder in "$top/tests/mcap" "$top/tests/ros2/upstream"; do
  if ! node "$top/scripts/npm-installed.cjs" "$folder" 2>/dev/null; then
    echo "install-deps: npm packages for ${folder#"$top"/}"
    (cd "$folder" && npm install --no-package-lock --no-audit --no-fund --loglevel=error)
    node "$top/scripts/npm-installed.cjs" "$folder"
  fi
done
