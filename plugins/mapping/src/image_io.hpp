#pragma once
// The depth-image readers and writers are the kit's (the hl2ss plugin decodes and encodes PNG frames too).
#include "cellmap/kit/image_io.hpp"

namespace cellmap::mapping {

using kit::check_depth_image;
using kit::decode_pgm;
using kit::decode_png;
using kit::encode_pgm16;
using kit::ImageSize;
using kit::load_depth_image;
using kit::pgm_size;
using kit::png_size;
using kit::read_file_bytes;
using kit::write_pgm16;
using kit::write_png16;

}  // namespace cellmap::mapping
