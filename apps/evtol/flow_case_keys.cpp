// The registry of `evtol flow`'s case keys (case_keys.hpp): examples/flow holds a case of each
// kind. The readers (flow_case.cpp, flow_tree_case.cpp) take every key's bounds and choices from
// here, and `evtol keys --flow` writes the reference (docs/flow-case-keys.md).
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "case_key_builders.hpp"
#include "case_keys.hpp"

namespace evtol::app {
namespace {

using namespace key_builders;

KeySpec defaulting_to(KeySpec k, std::string from_case) {
  k.default_from_case = std::move(from_case);
  return k;
}

// The three parts of a flow state: the initial state, a region's, a far field's; those of a
// region or a far field default to the initial state's.
void add_state(std::vector<KeySpec>& k, const std::string& prefix, const std::string& of, const std::string& from_case = "") {
  k.push_back(defaulting_to(number(prefix + ".rho", "", positive(), "density of " + of + " (rho_inf = 1)"), from_case));
  k.push_back(defaulting_to(vector3(prefix + ".u", "", any(), "velocity of " + of + " (c_inf = 1)"), from_case));
  k.push_back(defaulting_to(number(prefix + ".p", "", positive(), "pressure of " + of + " (p_inf = 1/gamma)"), from_case));
}

// A star shape of a tree domain's mesh (its outer surface, or a shell's inner or outer one).
void add_shape(std::vector<KeySpec>& k, const std::string& prefix, const std::string& of) {
  k.push_back(choice(prefix + ".kind", {"box", "sphere", "cylinder"}, of));
  k.push_back(vector3(prefix + ".centre", "", any(), "its centre"));
  k.push_back(vector3(prefix + ".half_extents", "", positive(), "a box's half extents"));
  k.push_back(number(prefix + ".radius", "", positive(), "a sphere's or cylinder's radius"));
  k.push_back(vector3(prefix + ".axis", "", any(), "a cylinder's axis (nonzero)"));
  k.push_back(number(prefix + ".half_height", "", positive(), "a cylinder's half height"));
}

std::vector<KeySpec> make_flow_keys() {
  std::vector<KeySpec> k;
  // [mesh]: one generated or read mesh (a case without [domain] tables)
  k.push_back(defaulting_to(text("mesh.file", "a mesh file (.vtu, or what gmsh reads), relative to the case's folder"),
                            "none: a generated box"));
  k.push_back(defaulting_to(choice("mesh.generator", {"box_hexahedra", "box_tetrahedra", "box_mixed"},
                                   "the generated box's cells"),
                            "required without mesh.file"));
  k.push_back(vector3("mesh.cells", "", whole_between(1, 100000), "cells along x, y, z (box_tetrahedra: six per cube)"));
  k.push_back(vector3("mesh.lengths", "", positive(), "the box's sizes"));
  k.push_back(vector3("mesh.origin", "", any(), "the box's lowest corner"));
  k.push_back(number("mesh.jitter", "", between(0.0, 0.45), "random node displacement, in cell sizes"));
  k.push_back(integer("mesh.seed", whole_between(0, 9007199254740992), "the jitter's random seed"));
  k.push_back(boolean("mesh.renumber", "reverse Cuthill-McKee renumbering of the cells"));
  // [initial]
  add_state(k, "initial", "the initial state");
  add_state(k, "initial.region.<n>", "region n (numbered from 1; later regions win)", "the initial state's");
  k.push_back(vector3("initial.region.<n>.box.min", "", any(), "the region's lowest corner"));
  k.push_back(vector3("initial.region.<n>.box.max", "", any(), "the region's highest corner (above box.min)"));
  k.push_back(vector3("initial.vortex.centre", "", any(), "an isentropic vortex about the z axis through this point"));
  k.push_back(number("initial.vortex.strength", "", non_negative(), "its strength (a positive temperature at its centre)"));
  k.push_back(number("initial.vortex.radius", "", positive(), "its radius"));
  k.push_back(vector3("initial.gresho.centre", "", any(), "Gresho's vortex about the z axis through this point"));
  k.push_back(number("initial.gresho.mach", "", above_open(0.0, 0.5, "a number in (0, 0.5]"),
                     "its peak speed (at r = 0.2) over the default state's speed of sound"));
  k.push_back(vector3("initial.pulse.centre", "", any(), "a Gaussian pulse centred here"));
  k.push_back(number("initial.pulse.width", "", positive(), "its width"));
  const Bounds above_minus_one = above_open(-1.0, inf, "a number above -1");
  k.push_back(number("initial.pulse.rho", "", above_minus_one, "its relative density amplitude"));
  k.push_back(number("initial.pulse.p", "", above_minus_one, "its relative pressure amplitude"));
  // [boundary]: one table per boundary tag (per domain and tag in a tree)
  const std::vector<std::string> kinds{"slip_wall", "ground", "far_field", "symmetry"};
  k.push_back(choice("boundary.<tag>.kind", kinds, "the condition on the tag"));
  add_state(k, "boundary.<tag>", "a far field", "the initial state's");
  k.push_back(choice("boundary.<domain>.<tag>.kind", kinds, "a tree: the condition on a domain's tag"));
  add_state(k, "boundary.<domain>.<tag>", "a tree's far field", "the initial state's");
  // [time]
  k.push_back(number("time.dt", "", positive(), "the physical time step"));
  k.push_back(number("time.end_time", "", positive(), "the end time"));
  // [motion]: of the single mesh
  k.push_back(choice("motion.kind", {"none", "rigid", "deformation", "piston"}, "how the mesh moves"));
  k.push_back(vector3("motion.velocity", "", any(), "rigid, deformation: translation velocity"));
  k.push_back(vector3("motion.angular_velocity", "", any(), "rigid, deformation: angular velocity"));
  k.push_back(defaulting_to(vector3("motion.centre", "", any(), "rigid, deformation: the centre of the rotation"), "the box's centre"));
  k.push_back(number("motion.amplitude", "", between(0.0, 1.0), "deformation: its amplitude (required with it)"));
  k.push_back(number("motion.frequency", "", non_negative(), "deformation: its frequency (required with it)"));
  k.push_back(number("motion.speed", "", positive(), "piston: the piston's speed at xmin (required with it)"));
  // [solver]
  k.push_back(integer("solver.order", whole_between(1, 2), "spatial order"));
  k.push_back(choice("solver.limiter", {"van_leer_recast", "venkatakrishnan", "barth_jespersen", "none"},
                     "the limiter of the second-order reconstruction"));
  add_flux_keys(k, "solver");
  k.push_back(number("solver.entropy_fix", "", between(0.0, 1.0), "Harten's entropy fix of the acoustic waves"));
  k.push_back(number("solver.venkatakrishnan_k", "", positive(), "Venkatakrishnan's K"));
  k.push_back(number("solver.flux_level", "", between(0.5, 1.0), "theta: the fluxes at q^n + theta (q^{n+1} - q^n)"));
  k.push_back(number("solver.cfl", "", positive(), "the inner loop's pseudo Courant number"));
  k.push_back(integer("solver.max_inner", whole_between(1, 100000), "inner iterations per step at most"));
  k.push_back(number("solver.relative_drop", "", between(0.0, 1.0), "the residual drop that ends a step"));
  k.push_back(number("solver.absolute_floor", "", non_negative(), "the RMS residual that ends a step"));
  k.push_back(integer("solver.freeze_limiter_after", whole_between(0, 100000),
                      "iterations after which the limiters are held for the step (0: never)"));
  k.push_back(integer("solver.freeze_limiter_span", whole_between(1, 100000),
                      "the held limiters are the smallest of this many iterations up to the hold"));
  k.push_back(choice("solver.inner_scheme", inner_schemes(), "the inner (pseudo-time) scheme"));
  k.push_back(integer("solver.sweep_blocks", whole_between(1, 100000), "lu-sgs: blocks of cells swept in parallel"));
  k.push_back(integer("solver.krylov_dimension", whole_between(1, 1000), "newton-krylov: the Krylov space's size"));
  k.push_back(number("solver.krylov_tolerance", "", above_open(0.0, 1.0, "a number in (0, 1)"),
                     "newton-krylov: the linear residual's drop that ends them"));
  k.push_back(number("solver.max_capped_fraction", "", between(0.0, 1.0),
                     "a warning when more of the steps than this end at max_inner"));
  // [output]
  k.push_back(integer("output.every", whole_between(1, 100000000), "steps between saved flow fields"));
  k.push_back(boolean("output.cells_csv", "cells.csv of the last state"));
  // [exact]
  k.push_back(choice("exact.kind", {"none", "sod", "free_stream", "vortex"}, "the exact solution the errors are taken against"));
  KeySpec position = defaulting_to(number("exact.position", "", any(), "sod: the diaphragm's x, inside the box"), "the box's middle");
  position.bounds_from_case = true;
  k.push_back(position);
  // [domain.<name>]: a tree of sliding domains
  k.push_back(defaulting_to(text("domain.<name>.parent", "the domain that holds it"), "none (the root)"));
  k.push_back(vector3("domain.<name>.velocity", "", any(), "the root: its translation velocity"));
  k.push_back(choice("domain.<name>.shape", {"sphere", "cylinder"}, "a child: the shape it turns as"));
  k.push_back(vector3("domain.<name>.centre", "", any(), "a child: the centre it turns about (its mesh's)"));
  k.push_back(vector3("domain.<name>.axis", "", any(), "a child: the axis it turns about (its mesh's)"));
  k.push_back(number("domain.<name>.rate", "", any(), "a child: its turn rate relative to its parent"));
  k.push_back(text("domain.<name>.tag_in_self", "a child: the tag of its outer surface"));
  k.push_back(text("domain.<name>.tag_in_parent", "a child: the tag of its hole in the parent"));
  k.push_back(defaulting_to(text("domain.<name>.mesh.file", "a mesh file for the domain, relative to the case's folder"),
                            "none: a generated star mesh"));
  k.push_back(defaulting_to(choice("domain.<name>.mesh.generator", {"star_ball", "star_shell"}, "a generated star mesh"),
                            "required without mesh.file"));
  k.push_back(vector3("domain.<name>.mesh.cells", "", whole_between(1, 10000), "cells of the star mesh's faces"));
  k.push_back(integer("domain.<name>.mesh.layers", whole_between(1, 10000), "layers of the star mesh"));
  k.push_back(number("domain.<name>.mesh.growth", "", positive(), "the layers' growth ratio"));
  k.push_back(boolean("domain.<name>.mesh.equal_angle_spacing", "equal-angle spacing on the star mesh's faces"));
  k.push_back(text("domain.<name>.mesh.surface_tag", "star_ball: the tag of its surface"));
  k.push_back(text("domain.<name>.mesh.inner_tag", "star_shell: the tag of its inner surface"));
  k.push_back(defaulting_to(text("domain.<name>.mesh.outer_tag", "star_shell: one tag for its whole outer surface"),
                            "this or outer_tags"));
  for (const char* face : {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"}) {
    k.push_back(defaulting_to(text(fmt::format("domain.<name>.mesh.outer_tags.{}", face),
                                   fmt::format("star_shell: the tag of the outer surface's {} face", face)),
                              "these or outer_tag"));
  }
  add_shape(k, "domain.<name>.mesh.shape", "star_ball: the shape of its surface");
  add_shape(k, "domain.<name>.mesh.inner", "star_shell: the shape of its inner surface");
  add_shape(k, "domain.<name>.mesh.outer", "star_shell: the shape of its outer surface");
  return k;
}

const std::vector<KeySpec>& flow_keys() {
  static const std::vector<KeySpec> k = make_flow_keys();
  return k;
}

std::vector<std::string_view> segments(std::string_view name) {
  std::vector<std::string_view> out;
  for (std::size_t start = 0;;) {
    const std::size_t dot = name.find('.', start);
    out.push_back(name.substr(start, dot == std::string_view::npos ? std::string_view::npos : dot - start));
    if (dot == std::string_view::npos) return out;
    start = dot + 1;
  }
}

bool matches(std::string_view pattern, std::string_view name) {
  const std::vector<std::string_view> p = segments(pattern), n = segments(name);
  if (p.size() != n.size()) return false;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i].starts_with('<') && p[i].ends_with('>')) {
      if (n[i].empty()) return false;
    } else if (p[i] != n[i]) {
      return false;
    }
  }
  return true;
}

}  // namespace

std::span<const KeySpec> flow_case_keys() { return flow_keys(); }

const KeySpec* find_flow_case_key(std::string_view name) {
  // A fixed name wins over a pattern ("boundary.<tag>.kind" would take "boundary.a.kind" either way).
  const KeySpec* found = nullptr;
  for (const KeySpec& k : flow_keys()) {
    if (k.name == name) return &k;
    if (found == nullptr && matches(k.name, name)) found = &k;
  }
  return found;
}

const KeySpec& flow_case_key(std::string_view name) {
  const KeySpec* k = find_flow_case_key(name);
  if (k == nullptr) throw std::logic_error(fmt::format("flow case key '{}' is not registered", name));
  return *k;
}

std::string flow_case_key_reference(const std::vector<const CaseFile*>& cases) {
  std::map<const KeySpec*, std::string> defaults;
  for (const CaseFile* c : cases) {
    for (const auto& [key, value] : c->defaults()) {
      if (const KeySpec* k = find_flow_case_key(key); k != nullptr) defaults.emplace(k, value);
    }
  }
  return key_reference(
      flow_keys(),
      [&](const KeySpec& k) -> std::optional<std::string> {
        if (!k.default_from_case.empty()) return k.default_from_case;
        const auto it = defaults.find(&k);
        if (it == defaults.end()) return std::nullopt;
        return it->second;
      },
      false);
}

}  // namespace evtol::app
