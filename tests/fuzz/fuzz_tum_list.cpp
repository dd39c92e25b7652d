// A TUM folder whose `depth.txt` is the input; groundtruth.txt and the one depth PNG it may name are valid.
#include "fuzz_input.hpp"
#include "tum_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  const fs::path dir = cellmap::fuzz::scratch() / "tum";
  static const bool ready = [&] {
    fs::create_directories(dir / "depth");
    fs::copy_file(fs::path(CELLMAP_FUZZ_DATA) / "rgbd/tum-single-frame/TUM_depth.png", dir / "depth/1.5.png",
                  fs::copy_options::overwrite_existing);
    const std::string gt = "# timestamp tx ty tz qx qy qz qw\n1.0 0 0 0 0 0 0 1\n2.0 0.1 0 0 0 0 0 1\n";
    cellmap::fuzz::write_file(dir / "groundtruth.txt", gt.data(), gt.size());
    return true;
  }();
  (void)ready;
  cellmap::fuzz::write_file(dir / "depth.txt", data, size);
  cellmap::mapping::TumOptions o;
  o.folder = dir;
  o.tolerance = 1.0;
  o.camera = {525, 525, 319.5, 239.5};
  cellmap::fuzz::refused_or_read([&] { cellmap::mapping::read_tum(o); });
  return 0;
}
