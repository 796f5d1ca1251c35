#include "experiment/provenance.h"

#include <fmt/format.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <vector>

#include "runtime/network.h"
#include "runtime/normc.h"
#include "sim/scenario.h"
#include "sim/text_file.h"

namespace norm::exp {

void Digest::word(std::uint64_t w) {
  h_ ^= w * 0x9e3779b97f4a7c15ull;
  h_ = ((h_ << 29) | (h_ >> 35)) * 0xbf58476d1ce4e5b9ull;
  ++n_;
}

Digest& Digest::add(std::string_view bytes) {
  word(bytes.size());  // "ab" + "c" and "a" + "bc" differ
  std::size_t i = 0;
  for (; i + 8 <= bytes.size(); i += 8) {
    std::uint64_t w;
    std::memcpy(&w, bytes.data() + i, 8);
    word(w);
  }
  std::uint64_t tail = 0;
  if (i < bytes.size()) std::memcpy(&tail, bytes.data() + i, bytes.size() - i);
  word(tail);
  return *this;
}

Digest& Digest::add(std::uint64_t v) {
  word(v);
  return *this;
}

Digest& Digest::add(double v) {
  std::uint64_t w;
  std::memcpy(&w, &v, 8);
  word(w);
  return *this;
}

std::uint64_t Digest::value() const {
  std::uint64_t h = h_ ^ n_;  // a final avalanche (splitmix64's)
  h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ull;
  h = (h ^ (h >> 27)) * 0x94d049bb133111ebull;
  return h ^ (h >> 31);
}

std::string Digest::hex() const { return fmt::format("{:016x}", value()); }

const std::string& build_digest() {
  static const std::string d = [] {
    std::ifstream in("/proc/self/exe", std::ios::binary);
    if (!in) return std::string("unreadable");
    Digest dg;
    std::vector<char> buf(1 << 20);
    while (in) {
      in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
      dg.add(std::string_view(buf.data(), static_cast<std::size_t>(in.gcount())));
    }
    return dg.hex();
  }();
  return d;
}

std::string norms_digest(const rt::Network& net) {
  rt::Network copy = net;
  // "dir/file.norm:12:3" -> "file.norm:12:3"
  static const std::regex loc(R"(^(.*/)([^/]+:[0-9]+:[0-9]+)$)");
  for (std::string& s : copy.symbols)
    if (s.find('/') != std::string::npos) s = std::regex_replace(s, loc, "$2");
  copy.module = std::filesystem::path(copy.module).filename().string();
  std::vector<std::uint8_t> bytes = rt::write_normc(copy);
  return Digest().add(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size())).hex();
}

std::string scenario_digest(const sim::Scenario& sc, std::string& error) {
  Digest d;
  for (const std::string& f : sc.sources) {
    std::string text;
    if (std::string why = sim::read_text_file(f, text, sim::InputLimits::kImageBytes); !why.empty()) {
      error = fmt::format("cannot read `{}` again to digest it: {}", f, why);
      return {};
    }
    d.add(std::filesystem::path(f).filename().string()).add(text);
  }
  // What the files make of it (an occupancy map's image is read through
  // its YAML, so its walls stand for it).
  d.add(sc.name).add(sc.duration).add(sc.time_step).add(sc.seed);
  for (const sim::Segment& w : sc.world.walls) d.add(w.a.x).add(w.a.y).add(w.b.x).add(w.b.y);
  d.add(static_cast<std::uint64_t>(sc.pedestrians.size()));
  for (const sim::PedestrianSpec& p : sc.pedestrians) d.add(p.start.x).add(p.start.y).add(p.speed);
  for (const sim::Vec2& p : sc.person.path) d.add(p.x).add(p.y);
  d.add(sc.person.speed).add(sc.robot.start.x).add(sc.robot.start.y);
  return d.hex();
}

}  // namespace norm::exp
