#include "runtime/normc.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>

#include "norm/agent.h"

namespace norm::rt {
namespace {

constexpr char kMagic[8] = {'N', 'O', 'R', 'M', 'C', '\x1a', '\n', '\0'};
constexpr std::size_t kHeader = 32;

std::uint64_t fnv1a(const std::uint8_t* p, std::size_t n) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
  return h;
}

struct Writer {
  std::vector<std::uint8_t> out;
  void raw(std::uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void operator()(std::uint8_t& v) { raw(v, 1); }
  void operator()(bool& v) { raw(v ? 1 : 0, 1); }
  void operator()(std::uint16_t& v) { raw(v, 2); }
  void operator()(std::uint32_t& v) { raw(v, 4); }
  void operator()(std::uint64_t& v) { raw(v, 8); }
  void operator()(std::int64_t& v) { raw(static_cast<std::uint64_t>(v), 8); }
  void operator()(double& v) {
    std::uint64_t b;
    std::memcpy(&b, &v, 8);
    raw(b, 8);
  }
  template <class E>
  void e(E& v, int /*max*/) { raw(static_cast<std::uint8_t>(v), 1); }
  void operator()(std::string& s) {
    raw(s.size(), 4);
    out.insert(out.end(), s.begin(), s.end());
  }
  template <class T, class F>
  void array(std::vector<T>& v, std::size_t /*min_bytes*/, F&& each) {
    raw(v.size(), 4);
    for (T& x : v) each(x);
  }
  bool ok() const { return true; }
};

struct Reader {
  const std::uint8_t* p;
  std::size_t n, at = 0;
  std::string error;
  bool take(std::size_t k) {
    if (!error.empty()) return false;
    if (n - at < k) {
      error = "truncated at byte " + std::to_string(kHeader + at);
      return false;
    }
    return true;
  }
  std::uint64_t raw(int bytes) {
    if (!take(static_cast<std::size_t>(bytes))) return 0;
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v |= std::uint64_t(p[at + static_cast<std::size_t>(i)]) << (8 * i);
    at += static_cast<std::size_t>(bytes);
    return v;
  }
  void operator()(std::uint8_t& v) { v = static_cast<std::uint8_t>(raw(1)); }
  void operator()(bool& v) {
    std::uint64_t b = raw(1);
    if (b > 1 && error.empty()) error = "bad bool at byte " + std::to_string(kHeader + at - 1);
    v = b == 1;
  }
  void operator()(std::uint16_t& v) { v = static_cast<std::uint16_t>(raw(2)); }
  void operator()(std::uint32_t& v) { v = static_cast<std::uint32_t>(raw(4)); }
  void operator()(std::uint64_t& v) { v = raw(8); }
  void operator()(std::int64_t& v) { v = static_cast<std::int64_t>(raw(8)); }
  void operator()(double& v) {
    std::uint64_t b = raw(8);
    std::memcpy(&v, &b, 8);
  }
  template <class E>
  void e(E& v, int max) {
    std::uint64_t b = raw(1);
    if (static_cast<int>(b) > max && error.empty()) error = "bad tag at byte " + std::to_string(kHeader + at - 1);
    v = static_cast<E>(b);
  }
  void operator()(std::string& s) {
    std::uint64_t len = raw(4);
    if (!take(static_cast<std::size_t>(len))) return;
    s.assign(reinterpret_cast<const char*>(p + at), static_cast<std::size_t>(len));
    at += static_cast<std::size_t>(len);
  }
  template <class T, class F>
  void array(std::vector<T>& v, std::size_t min_bytes, F&& each) {
    std::uint64_t count = raw(4);
    if (!error.empty()) return;
    if (count * min_bytes > n - at) {  // a corrupted count cannot make us allocate gigabytes
      error = "truncated: an array of " + std::to_string(count) + " records does not fit";
      return;
    }
    v.resize(static_cast<std::size_t>(count));
    for (T& x : v) {
      each(x);
      if (!error.empty()) return;
    }
  }
  bool ok() const { return error.empty(); }
};

template <class A>
void io(A& a, Val& v) {
  a.e(v.kind, 6);
  a(v.aux);
  a(v.integer);  // reals travel as their bits
}

template <class A>
void io(A& a, Network& n) {
  a(n.module);
  a.array(n.symbols, 4, [&](std::string& s) { a(s); });
  a.array(n.values, 13, [&](Val& v) { io(a, v); });
  a.array(n.enums, 12, [&](Enum& e) { a(e.name); a(e.first_value); a(e.n_values); });
  a.array(n.enum_values, 4, [&](std::uint32_t& s) { a(s); });
  a.array(n.types, 16, [&](ObjType& t) { a(t.name); a(t.first_slot); a(t.n_slots); a(t.link); });
  a.array(n.slots, 20, [&](Slot& s) {
    a(s.name); a(s.type); a.e(s.kind, 6); a(s.dim); a(s.ref); a.e(s.origin, 3);
    a(s.unique); a(s.multiple); a(s.optional); a(s.has_initial); io(a, s.initial);
  });
  a.array(n.outputs, 10, [&](Output& o) { a(o.name); a.e(o.kind, 6); a(o.dim); a(o.ref); io(a, o.value); });
  a.array(n.const_tests, 9, [&](ConstTest& t) { a.e(t.rel, 6); a(t.first); a(t.count); });
  a.array(n.alpha, 12, [&](AlphaMem& m) { a(m.slot); a(m.first_test); a(m.n_tests); });
  a.array(n.join_tests, 13, [&](JoinTest& t) {
    a.e(t.rel, 6); a.e(t.field, 1); a.e(t.other, 1); a(t.levels_up); a(t.offset);
  });
  a.array(n.nodes, 41, [&](Node& nd) {
    a.e(nd.kind, 6); a(nd.parent); a(nd.amem); a(nd.first_test); a(nd.n_tests); a(nd.partner);
    a(nd.conjuncts); a(nd.production); a(nd.depth); a(nd.first_child); a(nd.n_children);
  });
  a.array(n.children, 4, [&](std::uint32_t& c) { a(c); });
  a.array(n.productions, 41, [&](Production& p) {
    a(p.name); a.e(p.kind, 2); a(p.node); a(p.first_action); a(p.n_actions); a(p.first_var); a(p.n_vars);
    a(p.first_cond); a(p.n_conds); a(p.tier); a(p.loc); a(p.doc);
  });
  a.array(n.vars, 9, [&](Var& v) { a(v.name); a(v.depth); a.e(v.field, 1); });
  a.array(n.conds, 12, [&](CondInfo& c) { a(c.text); a(c.node); a(c.loc); });
  a.array(n.actions, 23, [&](Action& ac) { a.e(ac.kind, 2); a(ac.target); a(ac.is_var); a(ac.var); io(a, ac.value); });
  a.array(n.operators, 4, [&](std::uint32_t& o) { a(o); });
  a.array(n.tiers, 4, [&](std::string& s) { a(s); });
  a.array(n.preferences, 25, [&](Preference& p) {
    a.e(p.kind, 7); a(p.left); a(p.right); a(p.weight); a(p.when); a(p.loc);
  });
  Policies& po = n.policies;
  a.e(po.tie, 2); a.e(po.conflict, 1); a(po.none_keep_previous); a(po.none_behavior);
  a(po.none_first_action); a(po.none_n_actions);
}

}  // namespace

std::vector<std::uint8_t> write_normc(const Network& net) {
  Writer w;
  Network copy = net;  // io() takes mutable references for both directions
  io(w, copy);
  std::vector<std::uint8_t> out(kHeader);
  std::memcpy(out.data(), kMagic, 8);
  auto put = [&](std::size_t at, std::uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) out[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(v >> (8 * i));
  };
  put(8, kNormcVersion, 4);
  put(12, 0, 4);
  put(16, w.out.size(), 8);
  put(24, fnv1a(w.out.data(), w.out.size()), 8);
  out.insert(out.end(), w.out.begin(), w.out.end());
  return out;
}

bool read_normc(const std::vector<std::uint8_t>& bytes, Network& out, std::string& error) {
  if (bytes.size() < kHeader) {
    error = "not a .normc file: " + std::to_string(bytes.size()) + " bytes, shorter than the header";
    return false;
  }
  if (std::memcmp(bytes.data(), kMagic, 8) != 0) {
    error = "not a .normc file (bad magic)";
    return false;
  }
  auto get = [&](std::size_t at, int n) {
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= std::uint64_t(bytes[at + static_cast<std::size_t>(i)]) << (8 * i);
    return v;
  };
  std::uint64_t version = get(8, 4), flags = get(12, 4), len = get(16, 8), sum = get(24, 8);
  if (version != kNormcVersion) {
    error = ".normc version " + std::to_string(version) + ", this runtime reads version " +
            std::to_string(kNormcVersion) + ": rebuild it with `norm build`";
    return false;
  }
  if (flags != 0) {
    error = "bad .normc flags";
    return false;
  }
  if (len != bytes.size() - kHeader) {
    error = "truncated or padded .normc: the header says " + std::to_string(len) + " payload bytes, the file has " +
            std::to_string(bytes.size() - kHeader);
    return false;
  }
  if (fnv1a(bytes.data() + kHeader, static_cast<std::size_t>(len)) != sum) {
    error = "corrupted .normc: the checksum does not match";
    return false;
  }
  Reader r{bytes.data() + kHeader, static_cast<std::size_t>(len), 0, {}};
  Network n;
  io(r, n);
  if (r.error.empty() && r.at != r.n) r.error = "trailing bytes after the network";
  if (!r.error.empty()) {
    error = "corrupted .normc: " + r.error;
    return false;
  }
  std::string v = n.validate();
  if (!v.empty()) {
    error = "corrupted .normc: " + v;
    return false;
  }
  out = std::move(n);
  return true;
}

NetworkPtr load_normc_bytes(const std::vector<std::uint8_t>& bytes, std::string& error) {
  auto net = std::make_shared<Network>();
  if (!read_normc(bytes, *net, error)) return nullptr;
  return net;
}

NetworkPtr load_normc(const std::string& path, std::string& error) {
  // a regular file of at most kMaxNormcBytes, checked before reading (not
  // /dev/zero, a pipe or a directory); the reader checks every count against it
  constexpr std::uintmax_t kMaxNormcBytes = std::uintmax_t{64} << 20;
  std::error_code ec;
  std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) {
    error = path + ": cannot open it: " + (ec ? ec.message() : std::string("No such file or directory"));
    return nullptr;
  }
  if (!std::filesystem::is_regular_file(st)) {
    error = path + ": not a regular file";
    return nullptr;
  }
  if (std::uintmax_t size = std::filesystem::file_size(path, ec); ec || size > kMaxNormcBytes) {
    error = path + ": " + (ec ? "cannot read its size" : std::to_string(size) + " bytes, over the limit of " +
                                                              std::to_string(kMaxNormcBytes));
    return nullptr;
  }
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = path + ": cannot open it: " + (errno ? std::strerror(errno) : "the open failed");
    return nullptr;
  }
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  NetworkPtr n = load_normc_bytes(bytes, error);
  if (!n) error = path + ": " + error;
  return n;
}

}  // namespace norm::rt
