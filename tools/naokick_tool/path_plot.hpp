#pragma once
// The paper's Fig. 9: the path of the foot's contact point in 3-D — q1 dotted, q2 solid, the
// contact marked — drawn in an oblique projection with OpenCV and written as PNG.

#include <string>

#include "naokick/kick/cubic_segments.hpp"

namespace naokick::tool {

/// Writes the plot; throws UsageError when the file cannot be written. Not real-time safe.
void writePathPlot(const kick::CubicSegments& segments, const std::string& pngPath,
                   const std::string& title);

}  // namespace naokick::tool
