#pragma once
// The version of what the renderer draws. Bump it with every change that alters rendered
// bytes (geometry, shading, camera effects, noise): eval's frame folders (--frames DIR)
// reuse a stored frame only when it was rendered by this version, so a renderer change
// is never scored on frames the old one drew.

namespace lineseg::scenegen {

inline constexpr const char* kRenderVersion = "2026-12-24 ziggurat camera noise";

}  // namespace lineseg::scenegen
