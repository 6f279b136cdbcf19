// bench/stability/roundings.cpp: see roundings.hpp. IA pure and AA pure
// under each rounding: four ray casters per surface (render_as).
#include "roundings.hpp"

#include <array>
#include <cmath>
#include <cstdint>

#include "cases.hpp"
#include "format.hpp"
#include "marks.hpp"
#include "methods.hpp"

namespace stability {

namespace {

constexpr std::array<std::size_t, 2> methods = {ia_pure, aa_pure};

template <class S>
rounding_study compare(const S& surface, const std::filesystem::path& dir, int size,
                       unsigned threads) {
  rounding_study study{std::string(surface.title), {}, {}, {}};
  std::size_t most = 0;
  for (const double tolerance : cancellation::tolerances)
    for (const std::size_t method : methods) {
      const config& m = our_methods[method];
      render_options o;
      o.width = o.height = size;
      o.threads = threads;
      o.tolerance = tolerance;
      const frame outward = render_as<rounding::outward>(m, surface, surface.view(), o);
      const frame none = render_as<rounding::none>(m, surface, surface.view(), o);
      rounding_comparison c{study.title, m.label, tolerance};
      const double absolute = tolerance * surface.view().bounds.diagonal();
      const auto unverified = [](pixel_status s) {
        return s == pixel_status::tolerance || s == pixel_status::resolution;
      };
      std::vector<std::uint8_t> marks(outward.status.size());
      for (std::size_t k = 0; k < marks.size(); ++k) {
        const bool hit_o = outward.status[k] != pixel_status::miss,
                   hit_n = none.status[k] != pixel_status::miss;
        c.hits += hit_o;
        c.unverified_outward += unverified(outward.status[k]);
        c.unverified_none += unverified(none.status[k]);
        if (hit_o != hit_n) {
          ++(hit_o ? c.lost : c.gained);
          marks[k] = 1;
        } else if (hit_o && std::abs(outward.depth[k] - none.depth[k]) > absolute) {
          if (none.depth[k] < outward.depth[k])
            ++c.nearer;
          else if (outward.status[k] == pixel_status::verified)
            ++c.deeper;
          marks[k] = 2;
        }
        if (hit_o && hit_n && outward.status[k] != none.status[k]) {
          ++c.status;
          if (!marks[k]) marks[k] = 3;
        }
        c.differing += marks[k] != 0;
      }
      if (study.image.empty() || c.differing > most) {
        most = c.differing;
        OIIO::ImageBuf buf = marked(outward, marks);
        study.image = std::string(surface.name) + "-rounding.png";
        study.image_config = std::string(m.label) + ", tolerance " + num(tolerance);
        write_png(buf, dir / study.image);
      }
      study.comparisons.push_back(c);
    }
  return study;
}

} // namespace

std::vector<double> rounding_tolerances() {
  return {std::begin(cancellation::tolerances), std::end(cancellation::tolerances)};
}

std::vector<std::string> rounding_methods() {
  std::vector<std::string> labels;
  for (const std::size_t m : methods)
    labels.push_back(our_methods[m].label);
  return labels;
}

std::vector<rounding_study> compare_roundings(const std::filesystem::path& dir, int size,
                                              unsigned threads) {
  std::vector<rounding_study> expanded, factored;
  cancellation::for_each_surface([&](const auto& e, const auto& f) {
    expanded.push_back(compare(e, dir, size, threads));
    factored.push_back(compare(f, dir, size, threads));
  });
  expanded.insert(expanded.end(), factored.begin(), factored.end());
  return expanded;
}

} // namespace stability
