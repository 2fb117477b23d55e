// The paper's psi (appendix A) as rows: support area, equal heights and spread of several
// supporters, centring and load centring (docs/end-space.md, terms 1-5).
#include "term_writer.hpp"

namespace lgp::levels::detail {

void TermWriter::supportArea(const SupportTerm& st) {
  const double scale = P.supportPrecision;
  const Vec2 H = geo(st.outer).supportHalf();
  auto bound = [&](const Vec2& l, const Vec2& w, const Vec2& lim) {
    for (int axis = 0; axis < 2; ++axis)
      for (double sign : {1.0, -1.0}) {
        begin(scale * (sign * l[axis] - lim[axis]));
        emit(st.inner, st.outer, w, sign * Vec2::Unit(axis), scale);
      }
  };
  Vec2 w;
  if (st.innerRound) {
    const Vec2 l = rel(st.inner, Vec2::Zero(), st.outer, &w);
    bound(l, w, H - Vec2::Constant(geo(st.inner).radius));
  } else {
    const Vec2 h = geo(st.inner).half;
    for (double sx : {1.0, -1.0})
      for (double sy : {1.0, -1.0}) {
        const Vec2 l = rel(st.inner, Vec2(sx * h.x(), sy * h.y()), st.outer, &w);
        bound(l, w, H);
      }
  }
}

// The supporters' top-centre points (the contact plane) in the first supporter's frame
// (scratch l, world: scratch w) and their mean (xy in that frame, z in the world).
Vec3 TermWriter::supportCentre(int b) {
  const auto& sup = S.supporters[b];
  scratch_.l.resize(sup.size());
  scratch_.w.resize(sup.size());
  Vec3 c = Vec3::Zero();
  for (size_t j = 0; j < sup.size(); ++j) {
    scratch_.l[j] = rel(sup[j], Vec2::Zero(), sup[0], &scratch_.w[j]);
    c += Vec3(scratch_.l[j].x(), scratch_.l[j].y(), top(sup[j]));
  }
  return c / static_cast<double>(sup.size());
}

// row += coef * a^T d(mean supporter point)/dq
void TermWriter::emitCentre(int b, const Vec2& a, double coef) {
  const auto& sup = S.supporters[b];
  const double k = static_cast<double>(sup.size());
  for (size_t j = 1; j < sup.size(); ++j) emit(sup[j], sup[0], scratch_.w[j], a, coef / k);
}

void TermWriter::multiSupport(int b) {
  const auto& sup = S.supporters[b];
  const double k = static_cast<double>(sup.size());
  // equal heights of the further supporters' tops (constant: heights are structural)
  for (size_t j = 1; j < sup.size(); ++j) begin(P.supportPrecision * (top(sup[j]) - top(sup[0])));
  // spread: w (1 - d_j), d_j = |p_j - c|, a distance, so any frame will do: the first
  // supporter's
  const Vec3 c = supportCentre(b);
  for (size_t j = 0; j < sup.size(); ++j) {
    const Vec3 v = Vec3(scratch_.l[j].x(), scratch_.l[j].y(), top(sup[j])) - c;
    const double d = v.norm();
    begin(P.spreadWeight * (1.0 - d));
    const Vec2 u = d > 1e-12 ? Vec2(v.head<2>() / d) : Vec2::Zero();
    // d(d) = u^T (dp_j - mean_i dp_i); p_0 is constant in its own frame
    for (size_t i = 1; i < sup.size(); ++i)
      emit(sup[i], sup[0], scratch_.w[i], u, -P.spreadWeight * ((i == j ? 1.0 : 0.0) - 1.0 / k));
  }
}

double TermWriter::centringWeight(int b) const {
  return S.supporters[b].size() >= 2 ? P.centringWeightSeveral : P.centringWeightSingle;
}

// weight * (bottom centre - supporters' centre), xy in the first supporter's frame (the squared
// norm, the cost, is that of the world-frame offset)
void TermWriter::centring(int b) {
  const double weight = centringWeight(b);
  const int s0 = S.supporters[b][0];
  const Vec3 c = supportCentre(b);
  Vec2 w;
  const Vec2 l = rel(b, Vec2::Zero(), s0, &w);
  for (int axis = 0; axis < 2; ++axis) {
    begin(weight * (l[axis] - c[axis]));
    emit(b, s0, w, Vec2::Unit(axis), weight);
    emitCentre(b, Vec2::Unit(axis), -weight);
  }
  begin(weight * (K.z(b) - geo(b).bottom - c.z()));
}

// weight * (mass-weighted centroid of the body and everything above it - supporters' centre)
void TermWriter::loadCentring(int b, const std::vector<int>& load) {
  const double weight = centringWeight(b);
  const int s0 = S.supporters[b][0];
  const Vec3 c = supportCentre(b);
  double mass = 0;
  for (int a : load) mass += geo(a).mass;
  Vec2 g = Vec2::Zero();
  Vec2 w;
  for (int a : load) g += geo(a).mass / mass * rel(a, Vec2::Zero(), s0, &w);
  for (int axis = 0; axis < 2; ++axis) {
    begin(weight * (g[axis] - c[axis]));
    for (int a : load) {
      rel(a, Vec2::Zero(), s0, &w);
      emit(a, s0, w, Vec2::Unit(axis), weight * geo(a).mass / mass);
    }
    emitCentre(b, Vec2::Unit(axis), -weight);
  }
}

}  // namespace lgp::levels::detail
