#!/usr/bin/env bash
# Fills third_party/ (ignored by git) with what the GPU machine cannot install (DESIGN §2: it has
# no package registry): the header-only Eigen, toml++ and CLI11 from /usr/include, the
# GoogleTest sources from /usr/src/googletest (built by cmake/dependencies.cmake when no GTest
# is installed), and FFTW (fftw3.h and the shared libraries, ~2.3 MB: ch3's CPU solver, which
# the ch3 GPU tests compare with). Run here, then name third_party in the device run's `carry`.
#   scripts/vendor_headers.sh
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
mkdir -p third_party/include
for dir in eigen3 toml++ CLI; do
  rm -rf "third_party/include/$dir"
  cp -r "/usr/include/$dir" third_party/include/
done
cp /usr/include/fftw3.h third_party/include/
mkdir -p third_party/lib
for lib in libfftw3 libfftw3_threads; do
  cp -L "/usr/lib/x86_64-linux-gnu/$lib.so.3" third_party/lib/
  cp -L "/usr/lib/x86_64-linux-gnu/$lib.so.3" "third_party/lib/$lib.so"  # a copy: links may not travel
done
rm -rf third_party/googletest
cp -r /usr/src/googletest third_party/googletest
du -sh third_party
