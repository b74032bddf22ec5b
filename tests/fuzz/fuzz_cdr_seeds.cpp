// fuzz_cdr_seeds DIR: writes fuzz_cdr's seeds into DIR, one file per message type: its index byte,
// then a valid sample (tests/unit/dds/samples.hpp) as the built vendor serializes it.
#include <cstdio>
#include <fstream>
#include <string>

#include "samples.hpp"
#include "upwash/dds/serialized.hpp"
#include "upwash/dds/topics.hpp"

int main(int argc, char** argv) {
  if (argc != 2 || std::string(argv[1]) == "--help") {
    std::fprintf(stderr, "usage: fuzz_cdr_seeds DIR (writes one seed per message type into DIR)\n");
    return argc == 2 ? 0 : 2;
  }
  int index = 0;
  bool ok = true;
  upwash::dds::testing::for_each_message([&]<class Msg>() {
    const std::string path = std::string(argv[1]) + "/" + std::string(upwash::dds::topic_name(upwash::dds::topic_of<Msg>));
    std::ofstream out(path, std::ios::binary);
    out.put(static_cast<char>(index++));
    for (std::uint8_t b : upwash::dds::serialize(upwash::dds::testing::make_sample<Msg>(1))) out.put(static_cast<char>(b));
    ok = ok && static_cast<bool>(out);
  });
  if (!ok) std::fprintf(stderr, "fuzz_cdr_seeds: cannot write into %s\n", argv[1]);
  return ok ? 0 : 1;
}
