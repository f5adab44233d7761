#include "solver/scenario/series_writer.hpp"

#include <cstdio>

#include "solver/scenario/atomic_write.hpp"

namespace mesosph::scenario {

template <int Dim>
SeriesWriter<Dim>::SeriesWriter(std::filesystem::path file, CaseKind kind, double publish_every_s)
    : file_(std::move(file)),
      kind_(kind),
      publish_every_s_(publish_every_s),
      last_publish_(std::chrono::steady_clock::now()) {
  text_ =
      "t,t_norm,front_x,height,L_norm,H_norm,kinetic_energy,active_fraction,step,dt,closest_pair,"
      "bulk_front_x,L_bulk_norm,stress_free_fraction";
  if (kind_ == CaseKind::dam_break) text_ += ",T,Z,eta";
  if (kind_ == CaseKind::block) text_ += ",block_displacement,block_velocity";
  text_ += "\n";
}

template <int Dim>
void SeriesWriter<Dim>::on_output(const sph::Simulation<Dim>&, const ColumnMetrics& m) {
  char row[512];
  std::snprintf(row, sizeof row,
                "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%llu,%.6g,%.4g,%.9g,%.9g,%.6g", m.t,
                m.t_norm, m.front_x, m.height, m.L_norm, m.H_norm, m.kinetic_energy,
                m.active_fraction, static_cast<unsigned long long>(m.step), m.dt, m.closest_pair,
                m.bulk_front_x, m.L_bulk_norm, m.stress_free_fraction);
  text_ += row;
  if (kind_ == CaseKind::dam_break) {
    std::snprintf(row, sizeof row, ",%.9g,%.9g,%.9g", m.T, m.Z, m.eta);
    text_ += row;
  }
  if (kind_ == CaseKind::block) {
    std::snprintf(row, sizeof row, ",%.9g,%.9g", m.block_displacement, m.block_velocity);
    text_ += row;
  }
  text_ += "\n";
  const std::chrono::duration<double> since = std::chrono::steady_clock::now() - last_publish_;
  if (since.count() >= publish_every_s_) finish();
}

template <int Dim>
void SeriesWriter<Dim>::finish() {
  write_file_atomically(file_, text_);
  last_publish_ = std::chrono::steady_clock::now();
}

template <int Dim>
void SeriesWriter<Dim>::save_state(BinaryWriter& out) const {
  out.text(text_);
}

template <int Dim>
void SeriesWriter<Dim>::restore_state(BinaryReader& in) {
  std::string text = in.text();
  const std::string header = text_.substr(0, text_.find('\n') + 1);
  if (text.compare(0, header.size(), header) != 0)
    in.fail("series.csv rows of another kind of case (header differs)");
  text_ = std::move(text);
  finish();
}

template class SeriesWriter<2>;
template class SeriesWriter<3>;

}  // namespace mesosph::scenario
