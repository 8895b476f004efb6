#!/usr/bin/env bash
# Installs every Debian 12 package FingerJoint needs to build, test, benchmark and package.
# Idempotent: running it again installs nothing new. Needs root (or sudo).
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config git file
  # core libraries
  libopencv-dev libopencv-contrib-dev libeigen3-dev nlohmann-json3-dev libcli11-dev
  # GUI: Qt 6 (Widgets, OpenGLWidgets, Charts, TextToSpeech, SVG, translations)
  qt6-base-dev qt6-base-dev-tools libgl-dev libopengl-dev libglx-dev
  libqt6opengl6-dev  # Qt6Charts' CMake package needs Qt6OpenGL's config, which qt6-base-dev lacks
  qt6-charts-dev qt6-svg-dev qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools
  qt6-speech-dev qt6-declarative-dev  # Qt6TextToSpeech's CMake package needs Qt6QmlIntegration
  qt6-translations-l10n libqt6svg6 qt6-image-formats-plugins
  # VTK 9.1 (rendering only through our own Qt 6 QOpenGLWidget; never VTK's Qt 5 modules)
  libvtk9-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev googletest libbenchmark-dev valgrind
  xvfb xauth libgl1-mesa-dri mesa-utils
  # packaging checks
  dpkg-dev fakeroot lintian desktop-file-utils appstream
)

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update
$SUDO apt-get install -y --no-install-recommends "${packages[@]}"
