// Umbrella header: the whole public engine API.
#pragma once

#include "engine/buffer.hpp"
#include "engine/camera.hpp"
#include "engine/context.hpp"
#include "engine/deletion_queue.hpp"
#include "engine/grid.hpp"
#include "engine/image.hpp"
#include "engine/mesh.hpp"
#include "engine/offscreen_target.hpp"
#include "engine/pipeline.hpp"
#include "engine/png.hpp"
#include "engine/render_style.hpp"
#include "engine/render_target.hpp"
#include "engine/renderer.hpp"
#include "engine/scene.hpp"
#include "engine/swapchain.hpp"
#include "engine/window.hpp"
