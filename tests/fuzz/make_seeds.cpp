// SPDX-License-Identifier: BSD-3-Clause
// Writes the seed corpora of the fuzz targets from tests/data/hid: the raw descriptors, the
// descriptor+reports framing of decoder_fuzz, and the first lines of each .hid file.
// usage: make_seeds DATA_DIR OUT_DIR
#include <filesystem>
#include <fstream>
#include <iostream>

#include "sketch/tablet/hid_recording.h"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: make_seeds DATA_DIR OUT_DIR\n";
    return 2;
  }
  const fs::path out = argv[2];
  for (const char* sub : {"descriptor", "decoder", "recording"})
    fs::create_directories(out / sub);
  for (const auto& entry : fs::recursive_directory_iterator(argv[1])) {
    if (entry.path().extension() != ".hid") continue;
    const std::string stem = entry.path().stem().string();
    const auto rec = sketch::tablet::read_hid_recording_file(entry.path().string());
    std::ofstream(out / "descriptor" / (stem + ".bin"), std::ios::binary)
        .write(reinterpret_cast<const char*>(rec.descriptor.data()), rec.descriptor.size());
    std::ofstream dec(out / "decoder" / (stem + ".bin"), std::ios::binary);
    dec.put(char(rec.descriptor.size() & 0xFF)).put(char(rec.descriptor.size() >> 8));
    dec.write(reinterpret_cast<const char*>(rec.descriptor.data()), rec.descriptor.size());
    for (std::size_t i = 0; i < rec.events.size() && i < 40; ++i) {
      const auto& e = rec.events[i * 7 % rec.events.size()].data;
      dec.put(char(e.size()));
      dec.write(reinterpret_cast<const char*>(e.data()), e.size());
    }
    std::ifstream in(entry.path());
    std::ofstream head(out / "recording" / (stem + ".hid"));
    std::string line;
    for (int n = 0; n < 60 && std::getline(in, line); ++n)
      head << line << '\n';
  }
  return 0;
}
