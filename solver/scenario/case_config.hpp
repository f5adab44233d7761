#pragma once
// A case file, validated: every number has its unit and range checked before any work starts.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "solver/material/drucker_prager.hpp"
#include "solver/material/rve_material.hpp"
#include "solver/material/tait_fluid.hpp"
#include "solver/sph/sph_parameters.hpp"

namespace mesosph::scenario {

// What the scene measures besides the common series (front, height, energy).
enum class CaseKind { column, dam_break, block };
enum class GateMode { none, lift, remove };
enum class MaterialModel { tait_fluid, linear_elastic, drucker_prager, rve };

struct GeometryConfig {
  double column_length = 0.1;  // Li, m
  double column_height = 0.1;  // Hi, m
  double column_width = 0.05;  // 3D slab thickness between the side walls, m
  double column_offset = 0.0;  // x of the column's back face, m
  double tank_length = 0.5;    // floor length from x = 0, m
  double tank_height = 0.3;    // top of the domain, m
  bool back_wall = true;
  bool right_wall = false;
  GateMode gate = GateMode::lift;
  double gate_speed = 1.0;  // m/s (paper section 3.1)
  // Random offsets of the material lattice, uniform in +-lattice_jitter dx per axis (stress tests:
  // an irregular start), drawn from jitter_seed.
  double lattice_jitter = 0.0;
  std::uint64_t jitter_seed = 1;
};

enum class FloorCondition { coulomb, no_slip, free_slip };

struct FloorConfig {
  FloorCondition condition = FloorCondition::coulomb;
  double friction = 0.3;     // Coulomb coefficient mu (paper section 3.1)
  double incline_deg = 0.0;  // gravity tilted by this angle: a floor inclined at it
};

struct MaterialConfig {
  MaterialModel model = MaterialModel::drucker_prager;
  material::TaitFluidParameters fluid;
  material::DruckerPragerParameters solid;  // .elastic is used by linear_elastic too
  material::RveMaterialParameters rve;      // model = "3d-h": [material] density + [micro]
  double density() const {
    if (model == MaterialModel::tait_fluid) return fluid.density;
    if (model == MaterialModel::rve)
      return rve.density > 0.0 ? rve.density : material::granular_density(rve.micro);
    return solid.elastic.density;
  }
};

struct InitialStressConfig {
  double lateral_ratio = -1.0;  // K0 = sigma_h / sigma_v; < 0: the material's default
};

struct SettlingConfig {
  double duration = 0.0;  // s of damped settling before release (stage 1)
  double damping = -1.0;  // 1/s; < 0: critical damping of the column's fundamental mode
};

struct OutputConfig {
  double interval = 0.01;             // s between output frames
  bool particles = true;              // write particles.pvd + .vtp
  double rest_kinetic_energy = 1e-6;  // at rest: kinetic energy / (M g Hi) below this
  double checkpoint_interval = 0.0;   // s of simulated time between checkpoints; 0: none
};

// Tracked particles (paper Fig. 14a, A-F): the particle nearest each position at the start; their
// meso-scale state (Eq. 37) is recorded at the listed times into meso/.
struct ProbeConfig {
  std::vector<std::string> labels;
  std::vector<std::array<double, 3>> positions;  // m; z is ignored in plane strain
  std::vector<double> times;                     // s after release
};

struct CaseConfig {
  std::filesystem::path file;
  std::string name;
  // The case as TOML after the overrides, with its name written out: what a run stores as
  // DIR/case.toml and what a checkpoint's case hash is taken of. Reading it back gives the same
  // text, so a resume can tell its case from another.
  std::string resolved_text;
  CaseKind kind = CaseKind::column;
  int dimension = 2;
  double end_time = 1.0;  // s after release
  // s: the run ends once the kinetic energy has stayed below output.rest_kinetic_energy for this
  // long, counted from when a lifted gate clears the column's initial top (column_height /
  // gate_speed after release; at once without a lifted gate). 0: the run goes to end_time.
  double stop_at_rest = 0.0;
  double gravity = 9.81;  // m/s^2
  GeometryConfig geometry;
  FloorConfig floor;
  MaterialConfig material;
  sph::SphParameters sph;
  InitialStressConfig initial_stress;
  SettlingConfig settling;
  OutputConfig output;
  ProbeConfig probes;
};

// Reads and validates a case file; `overrides` are "section.key=value" pairs (TOML values) applied
// before validation. Throws CaseError naming the file and the key.
CaseConfig read_case_file(const std::filesystem::path& file,
                          const std::vector<std::string>& overrides = {});
CaseConfig parse_case(const std::string& text, const std::string& file_name,
                      const std::vector<std::string>& overrides = {});

}  // namespace mesosph::scenario
