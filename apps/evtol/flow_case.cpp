#include "flow_case.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>

#include <fmt/format.h>
#include <toml++/toml.h>
#include <Eigen/Geometry>

#include "case_keys.hpp"
#include "flux_choices.hpp"
#include "flow_tree_case.hpp"
#include "io/gmsh_mesh_reader.hpp"
#include "inner_scheme_choice.hpp"
#include "io/vtu_mesh_reader.hpp"
#include "mgfv/mesh_generators.hpp"

namespace evtol::app::flow {
namespace {

namespace fs = std::filesystem;

Eigen::Vector3d vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

Eigen::Vector3d vector3_or(CaseFile& c, const std::string& key, const Eigen::Vector3d& fallback) {
  return vec(c.vector3_or(key, {fallback.x(), fallback.y(), fallback.z()}));
}

}  // namespace

int integer_or(CaseFile& c, const std::string& key, int fallback) {
  // The registry's bounds of these keys are within int.
  return static_cast<int>(c.integer_or(key, fallback));
}

std::string required_choice(CaseFile& c, const std::string& file, const std::string& key) {
  const std::vector<std::string>& allowed = flow_case_key(key).choices;
  if (!c.has(key)) {
    const std::size_t dot = key.rfind('.');
    const std::string section = key.substr(0, dot);
    const std::string expected = fmt::format("expected one of \"{}\"", fmt::join(allowed, "\", \""));
    if (c.has(section)) throw c.error_at(section, fmt::format("missing key '{}' ({})", key.substr(dot + 1), expected));
    throw CaseError(fmt::format("{}: missing key '{}' ({})", file, key, expected));
  }
  return c.choice_or(key, allowed.front());
}

evtol::mgfv::Primitive read_state(CaseFile& c, const std::string& prefix, const evtol::mgfv::Primitive& fallback) {
  evtol::mgfv::Primitive w;
  w.rho = c.number_or(prefix + ".rho", fallback.rho);
  w.u = vector3_or(c, prefix + ".u", fallback.u);
  w.p = c.number_or(prefix + ".p", fallback.p);
  return w;
}

Boundary read_boundary(CaseFile& c, const std::string& file, const std::string& prefix, const std::string& tag,
                       const evtol::mgfv::Primitive& far) {
  Boundary b;
  b.tag = tag;
  b.kind_name = required_choice(c, file, prefix + ".kind");
  if (b.kind_name == "slip_wall") {
    b.condition.kind = evtol::mgfv::BoundaryKind::slip_wall;
  } else if (b.kind_name == "ground") {
    b.condition.kind = evtol::mgfv::BoundaryKind::ground;
  } else if (b.kind_name == "symmetry") {
    b.condition.kind = evtol::mgfv::BoundaryKind::symmetry;
  } else {
    b.condition.kind = evtol::mgfv::BoundaryKind::far_field;
    b.condition.far = read_state(c, prefix, far);
  }
  return b;
}

evtol::mgfv::Mesh read_mesh_file(CaseFile& c, const std::string& key, const std::filesystem::path& path) {
  try {
    return path.extension() == ".vtu" ? io::read_vtu_mesh(path) : io::read_gmsh_mesh(path);
  } catch (const std::exception& e) {
    throw c.error_at(key, e.what());
  }
}

namespace {

// The options that apply to a mesh whatever its source.
void read_mesh_options(CaseFile& c, MeshSpec& m) {
  m.jitter = c.number_or("mesh.jitter", m.jitter);
  m.seed = static_cast<std::uint64_t>(c.integer_or("mesh.seed", 1));
  m.renumber = c.boolean_or("mesh.renumber", m.renumber);
}

// A mesh file (path relative to the case's folder): VTK's .vtu, or anything gmsh reads (.msh).
// Read now: the motions and regions refer to the extents of the mesh.
MeshSpec read_single_mesh_file(CaseFile& c) {
  MeshSpec m;
  m.file = c.folder() / c.text("mesh.file");
  m.generator_name = "file";
  m.loaded = std::make_shared<const evtol::mgfv::Mesh>(read_mesh_file(c, "mesh.file", *m.file));
  const evtol::mgfv::NodeCoords& x = m.loaded->nodes();
  const auto [xmin, xmax] = std::minmax_element(x.x.begin(), x.x.end());
  const auto [ymin, ymax] = std::minmax_element(x.y.begin(), x.y.end());
  const auto [zmin, zmax] = std::minmax_element(x.z.begin(), x.z.end());
  m.origin = Eigen::Vector3d(*xmin, *ymin, *zmin);
  m.lengths = Eigen::Vector3d(*xmax, *ymax, *zmax) - m.origin;
  read_mesh_options(c, m);
  return m;
}

MeshSpec read_mesh(CaseFile& c, const std::string& file) {
  if (c.has("mesh.file")) return read_single_mesh_file(c);
  MeshSpec m;
  m.generator_name = required_choice(c, file, "mesh.generator");
  m.generator = m.generator_name == "box_hexahedra"    ? Generator::box_hexahedra
                : m.generator_name == "box_tetrahedra" ? Generator::box_tetrahedra
                                                       : Generator::box_mixed;
  const std::array<double, 3> n = c.vector3("mesh.cells");
  for (std::size_t i = 0; i < 3; ++i) {
    if (n[i] != std::floor(n[i])) {
      throw c.error_at("mesh.cells", fmt::format("expected whole numbers of cells; element {} is {:g}", i + 1, n[i]));
    }
    m.cells[i] = static_cast<int>(n[i]);
  }
  if (m.generator == Generator::box_mixed && m.cells[0] < 3) {
    throw c.error_at("mesh.cells", fmt::format("box_mixed needs at least 3 cells in x, got {}", m.cells[0]));
  }
  const double total = static_cast<double>(m.cells[0]) * m.cells[1] * m.cells[2] *
                       (m.generator == Generator::box_tetrahedra ? 6.0 : 1.0);
  if (total > 5e7)
    throw c.error_at("mesh.cells", fmt::format("{:.3g} cells is more than this command handles (5e7)", total));
  m.lengths = vec(c.vector3("mesh.lengths"));
  m.origin = vector3_or(c, "mesh.origin", m.origin);
  read_mesh_options(c, m);
  return m;
}

void read_initial(CaseFile& c, FlowCase& f) {
  f.initial = read_state(c, "initial", evtol::mgfv::still_air(f.op.gas));
  int i = 1;
  for (;; ++i) {
    const std::string prefix = fmt::format("initial.region.{}", i);
    if (!c.has(prefix)) break;
    Region r;
    r.min = vec(c.vector3(prefix + ".box.min"));
    r.max = vec(c.vector3(prefix + ".box.max"));
    for (int k = 0; k < 3; ++k) {
      if (!(r.max[k] > r.min[k])) {
        throw c.error_at(prefix + ".box.max", fmt::format("expected each component above box.min; component {} is "
                                                          "{:g}, box.min has {:g}",
                                                          k + 1, r.max[k], r.min[k]));
      }
    }
    r.state = read_state(c, prefix, f.initial);
    f.regions.push_back(r);
  }
  if (i == 1 && c.has("initial.region")) {
    throw c.error_at("initial.region",
                     "expected numbered tables [initial.region.1], [initial.region.2], ... "
                     "(later ones win)");
  }
  if (c.has("initial.vortex")) {
    Vortex v;
    v.centre = vec(c.vector3("initial.vortex.centre"));
    v.strength = c.number("initial.vortex.strength");
    v.radius = c.number_or("initial.vortex.radius", v.radius);
    const double g = f.op.gas.gamma;
    const double dip =
        (g - 1.0) * v.strength * v.strength / (8.0 * g * std::numbers::pi * std::numbers::pi) * std::exp(1.0);
    if (!(dip < 1.0)) {
      throw c.error_at(
          "initial.vortex.strength",
          fmt::format("a vortex of strength {:g} has no positive temperature at its centre "
                      "(T/T_inf = 1 - {:.4g}); expected a strength below {:.4g}",
                      v.strength, dip,
                      std::sqrt(8.0 * g * std::numbers::pi * std::numbers::pi / ((g - 1.0) * std::exp(1.0)))));
    }
    f.vortex = v;
  }
  if (c.has("initial.gresho")) {
    if (f.vortex) {
      throw c.error_at("initial.gresho", "a case holds one vortex: [initial.vortex] or [initial.gresho], not both");
    }
    Gresho g;
    g.centre = vec(c.vector3("initial.gresho.centre"));
    g.mach = c.number("initial.gresho.mach");
    f.gresho = g;
  }
  if (c.has("initial.pulse")) {
    Pulse pulse;
    pulse.centre = vec(c.vector3("initial.pulse.centre"));
    pulse.width = c.number("initial.pulse.width");
    pulse.rho = c.number_or("initial.pulse.rho", 0.0);
    pulse.p = c.number_or("initial.pulse.p", 0.0);
    f.pulse = pulse;
  }
}

void read_boundaries(CaseFile& c, FlowCase& f, const std::vector<std::string>& names) {
  const std::string& file = f.source;
  for (const std::string& name : names) f.boundaries.push_back(read_boundary(c, file, "boundary." + name, name, f.initial));
}

void read_motion(CaseFile& c, FlowCase& f) {
  Motion& m = f.motion;
  m.kind_name = c.choice_or("motion.kind", "none");
  m.centre = f.mesh.origin + 0.5 * f.mesh.lengths;
  const auto rigid_part = [&] {
    m.velocity = vector3_or(c, "motion.velocity", m.velocity);
    m.angular_velocity = vector3_or(c, "motion.angular_velocity", m.angular_velocity);
    m.centre = vector3_or(c, "motion.centre", m.centre);
  };
  if (m.kind_name == "none") {
    m.kind = MotionKind::none;
  } else if (m.kind_name == "rigid") {
    m.kind = MotionKind::rigid;
    rigid_part();
  } else if (m.kind_name == "deformation") {
    m.kind = MotionKind::deformation;
    m.amplitude = c.number("motion.amplitude");
    m.frequency = c.number("motion.frequency");
    rigid_part();
  } else {
    m.kind = MotionKind::piston;
    m.speed = c.number("motion.speed");
  }
}

void read_solver(CaseFile& c, FlowCase& f) {
  const int order = integer_or(c, "solver.order", 2);
  f.op.second_order = order == 2;
  f.limiter_name = c.choice_or("solver.limiter", "van_leer_recast");
  f.op.limiter = f.limiter_name == "van_leer_recast"   ? evtol::mgfv::Limiter::van_leer_recast
                 : f.limiter_name == "venkatakrishnan" ? evtol::mgfv::Limiter::venkatakrishnan
                 : f.limiter_name == "barth_jespersen" ? evtol::mgfv::Limiter::barth_jespersen
                                                       : evtol::mgfv::Limiter::none;
  read_flux_options(c, "solver", f.op);
  f.op.roe.entropy_fix = c.number_or("solver.entropy_fix", f.op.roe.entropy_fix);
  f.op.venkatakrishnan_k = c.number_or("solver.venkatakrishnan_k", f.op.venkatakrishnan_k);
  f.op.flux_level = c.number_or("solver.flux_level", f.op.flux_level);
  f.dual.cfl = c.number_or("solver.cfl", f.dual.cfl);
  f.dual.max_iterations = integer_or(c, "solver.max_inner", f.dual.max_iterations);
  f.dual.relative_drop = c.number_or("solver.relative_drop", f.dual.relative_drop);
  f.dual.absolute_floor = c.number_or("solver.absolute_floor", f.dual.absolute_floor);
  // 0 (never) unless asked: the limiters are held after that many iterations of a step.
  f.dual.freeze_limiter_after =
      integer_or(c, "solver.freeze_limiter_after", f.dual.freeze_limiter_after);
  // 1 unless asked: the held values are the smallest of that many iterations' up to the hold.
  f.dual.freeze_limiter_span = integer_or(c, "solver.freeze_limiter_span", f.dual.freeze_limiter_span);
  f.dual.scheme = parse_inner_scheme(c.choice_or("solver.inner_scheme", evtol::mgfv::to_string(f.dual.scheme)));
  f.dual.sweep_blocks = integer_or(c, "solver.sweep_blocks", f.dual.sweep_blocks);
  f.dual.krylov_dimension = integer_or(c, "solver.krylov_dimension", f.dual.krylov_dimension);
  f.dual.krylov_tolerance =
      c.number_or("solver.krylov_tolerance", f.dual.krylov_tolerance);
  f.max_capped_fraction = c.number_or("solver.max_capped_fraction", f.max_capped_fraction);
}

void read_exact(CaseFile& c, FlowCase& f) {
  Exact& e = f.exact;
  e.kind_name = c.choice_or("exact.kind", "none");
  e.kind = e.kind_name == "sod"           ? ExactKind::sod
           : e.kind_name == "free_stream" ? ExactKind::free_stream
           : e.kind_name == "vortex"      ? ExactKind::vortex
                                          : ExactKind::none;
  if (e.kind == ExactKind::sod) {
    const double lo = f.mesh.origin.x(), hi = lo + f.mesh.lengths.x();
    e.position = c.number_or("exact.position", 0.5 * (lo + hi),
                             Bounds{lo, hi, true, fmt::format("an x inside the box, in ({:g}, {:g})", lo, hi)});
    if (f.tree && f.tree->domains.front().velocity != Eigen::Vector3d::Zero()) {
      throw c.error_at("exact.kind",
                       fmt::format("the Sod solution is for a fixed tube; expected the root domain '{}' without a "
                                   "velocity (its inner domains may turn)",
                                   f.tree->domains.front().name));
    }
    if (f.motion.kind != MotionKind::none) {
      throw c.error_at("exact.kind", "the Sod solution is for a fixed tube; expected motion.kind = \"none\"");
    }
  }
  if (e.kind == ExactKind::vortex && !f.vortex) {
    throw c.error_at("exact.kind",
                     "\"vortex\" compares with the [initial.vortex] carried by the flow; the case has none");
  }
}

}  // namespace

FlowCase read_flow_case(CaseFile& c, const fs::path& file, const std::vector<std::string>& boundary_names) {
  c.bind_registry(&find_flow_case_key);
  FlowCase f;
  f.source = file.string();
  f.name = file.stem().string();
  if (c.has("domain")) {
    // A tree: the domains carry the meshes and the motions; the "box" of [exact] and the
    // regions is the bounding box of all their nodes.
    for (const char* single : {"mesh", "motion"}) {
      if (c.has(single)) {
        throw c.error_at(single, fmt::format("a case with [domain] tables gives each domain its own mesh and motion "
                                             "([domain.<name>.mesh], velocity or rate); [{}] is for single-domain "
                                             "cases",
                                             single));
      }
    }
    f.tree = read_tree_domains(c);
    f.mesh.generator_name = "tree";
    f.mesh.origin = f.tree->box_min;
    f.mesh.lengths = f.tree->box_max - f.tree->box_min;
    f.mesh.renumber = false;
  } else {
    f.mesh = read_mesh(c, f.source);
  }
  read_initial(c, f);
  if (f.tree) {
    read_tree_boundaries(c, *f.tree, f.initial);
  } else {
    read_boundaries(c, f, boundary_names);
  }
  f.dt = c.number("time.dt");
  f.end_time = c.number("time.end_time");
  if (!f.tree) read_motion(c, f);
  if (f.motion.kind == MotionKind::piston && !(f.motion.speed * f.end_time < f.mesh.lengths.x())) {
    throw c.error_at("motion.speed",
                     fmt::format("at {:g} the piston reaches the xmax end of the {:g} long box at "
                                 "t = {:g}, before time.end_time = {:g}",
                                 f.motion.speed, f.mesh.lengths.x(), f.mesh.lengths.x() / f.motion.speed, f.end_time));
  }
  read_solver(c, f);
  f.every = integer_or(c, "output.every", f.every);
  f.cells_csv = c.boolean_or("output.cells_csv", f.cells_csv);
  read_exact(c, f);
  if (f.end_time / f.dt > 1e7) {
    throw c.error_at("time.dt", fmt::format("{:.3g} steps to time.end_time = {:g}; expected at most 1e7",
                                            f.end_time / f.dt, f.end_time));
  }
  c.reject_unknown_keys();
  return f;
}

evtol::mgfv::Mesh generate_mesh(const MeshSpec& s) {
  const auto [nx, ny, nz] = s.cells;
  evtol::mgfv::Mesh mesh = s.loaded                                   ? *s.loaded
                    : s.generator == Generator::box_hexahedra    ? evtol::mgfv::box_hexahedra(nx, ny, nz, s.lengths, s.origin)
                    : s.generator == Generator::box_tetrahedra ? evtol::mgfv::box_tetrahedra(nx, ny, nz, s.lengths, s.origin)
                                                               : evtol::mgfv::box_mixed(nx, ny, nz, s.lengths, s.origin);
  if (s.jitter > 0.0) evtol::mgfv::jitter(mesh, s.jitter, s.seed);
  return mesh;
}

evtol::mgfv::Primitive vortex_state(const FlowCase& c, const Eigen::Vector3d& x, double t) {
  evtol::mgfv::Primitive w = c.initial;
  if (!c.vortex) return w;
  const Vortex& v = *c.vortex;
  const double g = c.op.gas.gamma;
  const Eigen::Vector3d centre = v.centre + c.initial.u * t;
  const double dx = (x.x() - centre.x()) / v.radius, dy = (x.y() - centre.y()) / v.radius;
  const double r2 = dx * dx + dy * dy;
  const double pi = std::numbers::pi;
  const double temperature = 1.0 - (g - 1.0) * v.strength * v.strength / (8.0 * g * pi * pi) * std::exp(1.0 - r2);
  w.rho = c.initial.rho * std::pow(temperature, 1.0 / (g - 1.0));
  w.p = c.initial.p * std::pow(temperature, g / (g - 1.0));
  const double swirl = v.strength / (2.0 * pi) * std::sqrt(c.initial.p / c.initial.rho) * std::exp(0.5 * (1.0 - r2));
  w.u = c.initial.u + swirl * Eigen::Vector3d(-dy, dx, 0.0);
  return w;
}

evtol::mgfv::Primitive gresho_state(const FlowCase& c, const Eigen::Vector3d& x) {
  evtol::mgfv::Primitive w = c.initial;
  if (!c.gresho) return w;
  const Gresho& g = *c.gresho;
  const double dx = x.x() - g.centre.x(), dy = x.y() - g.centre.y();
  const double r = std::hypot(dx, dy);
  // phi (the swirl over U) and P, with P' = phi^2 / r (the derivation in flow_case.hpp).
  const auto big_p = [](double s) {
    if (s < 0.2) return 12.5 * s * s;
    if (s < 0.4) return 4.0 - 20.0 * s + 12.5 * s * s + 4.0 * std::log(5.0 * s);
    return 4.0 * std::log(2.0) - 2.0;
  };
  const double phi = r < 0.2 ? 5.0 * r : r < 0.4 ? 2.0 - 5.0 * r : 0.0;
  const double speed = g.mach * c.op.gas.sound_speed(c.initial);
  w.p = c.initial.p + c.initial.rho * speed * speed * (big_p(r) - big_p(0.4));
  // u_theta (-y', x') / r: phi / r is 5 at the centre.
  const double swirl = r > 0.0 ? speed * phi / r : 0.0;
  w.u = c.initial.u + swirl * Eigen::Vector3d(-dy, dx, 0.0);
  return w;
}

evtol::mgfv::Primitive initial_state(const FlowCase& c, const Eigen::Vector3d& x) {
  evtol::mgfv::Primitive w = c.vortex ? vortex_state(c, x, 0.0) : c.gresho ? gresho_state(c, x) : c.initial;
  if (c.pulse) {
    const double g = std::exp(-(x - c.pulse->centre).squaredNorm() / (c.pulse->width * c.pulse->width));
    w.rho *= 1.0 + c.pulse->rho * g;
    w.p *= 1.0 + c.pulse->p * g;
  }
  for (const Region& r : c.regions) {
    if ((x.array() >= r.min.array()).all() && (x.array() <= r.max.array()).all()) w = r.state;
  }
  return w;
}

NodeMotion::NodeMotion(const Motion& motion, Eigen::Matrix3Xd x0) : motion_(motion), x0_(std::move(x0)) {
  if (x0_.cols() == 0) {
    min_ = max_ = Eigen::Vector3d::Zero();
  } else {
    min_ = x0_.rowwise().minCoeff();
    max_ = x0_.rowwise().maxCoeff();
  }
}

Eigen::Matrix3Xd NodeMotion::at(double t) const {
  const Motion& m = motion_;
  if (m.kind == MotionKind::none) return x0_;
  Eigen::Matrix3Xd x(3, x0_.cols());
  const Eigen::Vector3d size = max_ - min_;
  if (m.kind == MotionKind::piston) {
    const double xp = m.speed * t;
    const double lx = size.x();
    for (Eigen::Index i = 0; i < x0_.cols(); ++i) {
      x.col(i) = x0_.col(i);
      x(0, i) = min_.x() + xp + (x0_(0, i) - min_.x()) * (lx - xp) / lx;
    }
    return x;
  }
  const double w = m.angular_velocity.norm();
  const Eigen::Matrix3d rotation =
      w > 0.0 ? Eigen::AngleAxisd(w * t, m.angular_velocity / w).toRotationMatrix() : Eigen::Matrix3d::Identity();
  const Eigen::Vector3d shift = m.centre + m.velocity * t;
  const double pi = std::numbers::pi;
  const double wave = m.kind == MotionKind::deformation ? m.amplitude * std::sin(2.0 * pi * m.frequency * t) : 0.0;
  for (Eigen::Index i = 0; i < x0_.cols(); ++i) {
    Eigen::Vector3d p = x0_.col(i);
    if (wave != 0.0) {
      const Eigen::Vector3d s = (p - min_).cwiseQuotient(size);
      const Eigen::Vector3d sn(std::sin(pi * s.x()), std::sin(pi * s.y()), std::sin(pi * s.z()));
      p += wave * size.cwiseProduct(Eigen::Vector3d(sn.y() * sn.z(), sn.z() * sn.x(), sn.x() * sn.y()));
    }
    x.col(i) = shift + rotation * (p - m.centre);
  }
  return x;
}

}  // namespace evtol::app::flow
