#pragma once
// Everything of lgp_render in one include.

#include "lgp/render/camera.hpp"
#include "lgp/render/context.hpp"
#include "lgp/render/draw_list.hpp"
#include "lgp/render/framebuffer.hpp"
#include "lgp/render/image.hpp"
#include "lgp/render/pick.hpp"
#include "lgp/render/renderer.hpp"
