// Embedding the norm runtime: compile a norm file (or load a .normc), feed
// it a person walking away from the robot through an open area into a
// corridor, and print the navigator settings each cycle, with the reason.
//
//   build/examples/embed/norm_embed_example norms/social-speed-complete.norm
#include <cstdio>
#include <string>

#include "norm/agent.h"
#include "norm/compile.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s FILE.norm|FILE.normc\n", argv[0]);
    return 2;
  }
  std::string path = argv[1], error;
  norm::rt::NetworkPtr net = path.size() > 6 && path.substr(path.size() - 6) == ".normc"
                                 ? norm::rt::load_normc(path, error)
                                 : norm::rt::compile_norm(path, error);
  if (!net) {
    std::fprintf(stderr, "%s", error.c_str());
    return 1;
  }
  norm::rt::Agent agent(net);

  // Resolve names once; then every update is an index and a value.
  norm::rt::AttrRef topology = agent.attr("environment", "topology");
  norm::rt::AttrRef density = agent.attr("environment", "density");
  norm::rt::AttrRef id = agent.attr("agent", "id"), target = agent.attr("agent", "target");
  norm::rt::AttrRef interaction = agent.attr("agent", "interaction"), distance = agent.attr("agent", "distance");
  norm::rt::ObjectId env, person;
  if (!agent.add_object("environment", &env).ok() || !agent.add_object("agent", &person).ok()) return 1;
  agent.set(env, density, agent.enum_value(density, "sparse"));
  agent.set(person, id, norm::rt::Val::int_(1));
  agent.set(person, target, norm::rt::Val::boolean(true));
  agent.set(person, interaction, agent.enum_value(interaction, "following"));
  // The attribute updated every cycle: a reference checked once, so that
  // each update checks only the value (the same effect and errors as
  // set(person, distance, ...)).
  norm::rt::InputRef person_distance;
  if (!agent.input_ref(person, distance, &person_distance).ok()) return 1;

  for (int cycle = 0; cycle < 12; ++cycle) {
    double d = 1.0 + 0.5 * cycle;  // the person walks away
    agent.set(env, topology, agent.enum_value(topology, cycle < 8 ? "open" : "corridor"));
    norm::rt::Status s = agent.set(person_distance, norm::rt::Val::real_(d));
    if (!s.ok()) {
      std::fprintf(stderr, "perception refused: %s\n", s.error.c_str());
      continue;
    }
    const norm::rt::Decision& dec = agent.step();
    std::string what = dec.selected != norm::rt::kNoId ? std::string(agent.operator_name(dec.selected))
                                                        : std::string("impasse ") + norm::rt::outcome_text(dec.outcome);
    std::printf("distance %.1f m: %-20s max-speed %s, follow-distance %s\n", d, what.c_str(),
                agent.format_output(agent.output("max-speed")).c_str(),
                agent.format_output(agent.output("follow-distance")).c_str());
  }
  return 0;
}
