// libFuzzer target over the .normc reader: any bytes are read, and what
// passes validation is run (a frame, cycles, explanations). The reader must
// refuse or accept cleanly; an accepted network must run without undefined
// behaviour. Seeds: the shipped norms, compiled (tools/fuzz.sh).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "norm/agent.h"
#include "runtime/network.h"
#include "runtime/normc.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint8_t> bytes(data, data + size);
  // Reseal: fix the length and the checksum, so that mutations reach the
  // payload reader and the validator instead of stopping at the header.
  if (bytes.size() >= 32) {
    std::uint64_t len = bytes.size() - 32, h = 0xcbf29ce484222325ull;
    for (std::size_t i = 32; i < bytes.size(); ++i) h = (h ^ bytes[i]) * 0x100000001b3ull;
    for (int k = 0; k < 8; ++k) {
      bytes[16 + static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(len >> (8 * k));
      bytes[24 + static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(h >> (8 * k));
    }
  }
  auto net = std::make_shared<norm::rt::Network>();
  std::string error;
  if (!norm::rt::read_normc(bytes, *net, error)) return 0;
  norm::rt::Agent agent(net);
  for (std::uint32_t t = 1; t < net->types.size(); ++t) {
    norm::rt::ObjectId id;
    if (!agent.add_object(net->sym(net->types[t].name), &id).ok()) continue;
    const norm::rt::ObjType& ty = net->types[t];
    for (std::uint32_t s = ty.first_slot; s < ty.first_slot + ty.n_slots; ++s)
      (void)agent.set(id, {s}, net->slots[s].kind == norm::rt::VKind::Real ? norm::rt::Val::real_(1.5)
                                                                        : norm::rt::Val::int_(1));
  }
  std::size_t sink = 0;
  for (int i = 0; i < 3; ++i) sink += agent.step().candidates.size();
  for (std::uint32_t p = 0; p < net->productions.size(); ++p) sink += agent.why(net->sym(net->productions[p].name)).size();
  sink += agent.preference_chain().size() + agent.working_memory().size();
  return sink == static_cast<std::size_t>(-1) ? 1 : 0;
}
