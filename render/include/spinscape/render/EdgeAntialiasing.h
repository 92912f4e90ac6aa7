#pragma once
// Fast approximate anti-aliasing on the CPU, applied to a read-back frame: the edge blend of
// FXAA (T. Lottes, "FXAA", NVIDIA 2009: luma contrast test, edge direction from the four
// half-pixel corner lumas, two and four taps along the edge) without its endpoint search.
// Why not VTK's FXAA pass: on llvmpipe it copies the frame into a texture and runs a shader
// with a dozen bilinear fetches for every pixel, about 36 ms of CPU per 1280x720 frame,
// as much as the whole scene (issue 12's movie speed). Here the contrast test rejects flat
// pixels (sky, ground, the aircraft's faces) after five luma reads, and only the few
// percent on edges are blended: a few milliseconds per frame.

#include "spinscape/render/Image.h"

namespace spinscape::render {

/// Smooths the staircase of polygon and line edges in image (in place). Pixels whose local
/// luma contrast is below max(1/16, 1/8 of the local maximum) are left exactly as they are.
void antialiasEdges(Image& image);

}  // namespace spinscape::render
