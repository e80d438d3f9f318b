#!/usr/bin/env bash
# Runs ctest in BUILD_DIR under a private Xvfb display, so window tests run on
# machines without a screen. Extra arguments go to ctest.
set -euo pipefail
build_dir=$1; shift
export VK_LOADER_DEBUG=${VK_LOADER_DEBUG:-}
# Vulkan validation layers are enabled by the tests themselves; make sure the
# loader finds them even when the environment points elsewhere.
unset VK_INSTANCE_LAYERS || true
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
exec xvfb-run -a -s "-screen 0 1280x1024x24" ctest --test-dir "$build_dir" --output-on-failure -j 2 "$@"
