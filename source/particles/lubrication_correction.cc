#include <dlmfd/core/input_error.h>
#include <dlmfd/particles/lubrication_correction.h>
#include <dlmfd/particles/resolved_lubrication_table.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

namespace dlmfd
{
  ResolvedResistance::ResolvedResistance()
    : ResolvedResistance(resolved_lubrication_csv)
  {}

  ResolvedResistance::ResolvedResistance(const std::string &csv)
  {
    std::istringstream in(csv);
    std::string        line;
    const std::string header = "geometry,a_over_h,pi,gap_over_h,resistance";
    std::getline(in, line);
    if (line.compare(0, header.size(), header) != 0)
      throw InputError("resolved lubrication table: the first line is <" + line + ">, not <" + header + ">");
    while (std::getline(in, line))
      {
        if (line.empty())
          continue;
        std::istringstream row(line);
        std::string        geometry, field[4];
        std::getline(row, geometry, ',');
        double value[4];
        try
          {
            for (int i = 0; i < 4; ++i)
              {
                std::getline(row, field[i], ',');
                std::size_t used = 0;
                value[i]         = std::stod(field[i], &used);
                if (field[i].find_first_not_of(" \r", used) != std::string::npos)
                  throw std::invalid_argument(field[i]);
              }
          }
        catch (const std::logic_error &)
          {
            throw InputError("resolved lubrication table: <" + line + "> is not " + header);
          }
        if (!(value[1] > 0.) || !(value[0] > 0.) || !std::isfinite(value[3]))
          throw InputError("resolved lubrication table: <" + line +
                           "> needs a_over_h > 0, pi > 0, a finite resistance");
        curves[geometry][value[0]][value[1]].emplace_back(value[2], value[3]);
      }
    for (auto &[geometry, by_radius] : curves)
      for (auto &[a, by_pi] : by_radius)
        for (auto &[pi, curve] : by_pi)
          std::sort(curve.begin(), curve.end());
    if (curves.empty())
      throw InputError("the resolved lubrication table has no rows");
    for (const char *geometry : {"pair_normal", "wall_normal", "wall_tangential"})
      if (curves.find(geometry) == curves.end())
        throw InputError(std::string("the resolved lubrication table has no ") + geometry + " rows");
  }

  ResolvedResistance ResolvedResistance::of(const CollisionParameters &parameters)
  {
    if (parameters.lubrication_table.empty())
      return ResolvedResistance();
    std::ifstream file(parameters.lubrication_table);
    if (!file)
      throw InputError("particles/collisions/lubrication calibration table: cannot read <" +
                       parameters.lubrication_table + ">");
    std::stringstream csv;
    csv << file.rdbuf();
    try
      {
        return ResolvedResistance(csv.str());
      }
    catch (const InputError &e)
      {
        throw InputError("particles/collisions/lubrication calibration table <" + parameters.lubrication_table +
                         ">: " + e.what());
      }
  }

  namespace
  {
    /// Linear in the gap; below the smallest tabulated gap the resolved
    /// resistance is taken as flat (the mesh sees no thinner gap).
    double interpolate(const std::vector<std::pair<double, double>> &curve, const double gap)
    {
      if (gap <= curve.front().first)
        return curve.front().second;
      const auto next = std::lower_bound(curve.begin(), curve.end(), std::make_pair(gap, -1e300));
      if (next == curve.end())
        return curve.back().second;
      const auto prev = next - 1;
      const double w  = (gap - prev->first) / (next->first - prev->first);
      return (1. - w) * prev->second + w * next->second;
    }
  } // namespace

  double ResolvedResistance::at_radius(const std::string &geometry, const ByPi &columns, const double pi,
                                       const double gap_over_h) const
  {
    auto check = [&](const Curve &curve) {
      if (gap_over_h > curve.back().first * (1. + 1e-9))
        {
          char m[600];
          std::snprintf(m, sizeof(m),
                        "collision model = soft contact: the lubrication correction is calibrated for gaps up to "
                        "%.3g cells, this case needs %.3g (%s); run bench/lubrication_calibration for it "
                        "(--radii-in-cells, --largest-gap; then set particles/collisions/lubrication calibration "
                        "table), or set particles/collisions/lubrication activation gap = 0",
                        curve.back().first, gap_over_h, geometry.c_str());
          throw InputError(m);
        }
      return interpolate(curve, gap_over_h);
    };
    // linear in log Pi between the columns around it, the nearest column outside them
    const auto upper = columns.lower_bound(pi);
    if (upper == columns.begin())
      return check(upper->second);
    if (upper == columns.end())
      return check(columns.rbegin()->second);
    const auto   lower = std::prev(upper);
    const double w     = std::log(pi / lower->first) / std::log(upper->first / lower->first);
    return (1. - w) * check(lower->second) + w * check(upper->second);
  }

  std::pair<double, double> ResolvedResistance::radii(const std::string &geometry) const
  {
    const auto g = curves.find(geometry);
    if (g == curves.end())
      throw InputError("collision model = soft contact: the resolved lubrication table has no " + geometry +
                       " rows; run bench/lubrication_calibration for them (spheres: --dimension 3; then set "
                       "particles/collisions/lubrication calibration table), or set "
                       "particles/collisions/lubrication activation gap = 0");
    return {g->second.begin()->first, g->second.rbegin()->first};
  }

  double ResolvedResistance::operator()(const std::string &geometry, const double a_over_h, const double pi,
                                        const double gap_over_h) const
  {
    const auto g = curves.find(geometry);
    AssertThrow(g != curves.end(), ExcMessage("no resolved lubrication curve <" + geometry + ">"));
    const auto  &by_radius = g->second;
    const double lo = by_radius.begin()->first, hi = by_radius.rbegin()->first;
    auto         fail = [&](const char *what, const double value) {
      char m[600];
      std::snprintf(m, sizeof(m),
                    "collision model = soft contact: the lubrication correction is calibrated for %s, this case "
                    "needs %.3g (%s); run bench/lubrication_calibration for it (--radii-in-cells, --largest-gap; "
                    "then set particles/collisions/lubrication calibration table), or set "
                    "particles/collisions/lubrication activation gap = 0",
                    what, value, geometry.c_str());
      throw InputError(m);
    };
    if (a_over_h < lo * (1. - 1e-12) || a_over_h > hi * (1. + 1e-12))
      fail(("radii of " + std::to_string(int(lo)) + " to " + std::to_string(int(hi)) + " cells").c_str(),
           a_over_h);
    auto upper = by_radius.lower_bound(a_over_h * (1. - 1e-12));
    if (upper == by_radius.end())
      --upper;
    const bool on_a_radius = std::abs(upper->first - a_over_h) <= 1e-12 * a_over_h;
    const auto lower       = upper == by_radius.begin() || on_a_radius ? upper : std::prev(upper);
    if (lower == upper)
      return at_radius(geometry, upper->second, pi, gap_over_h);
    const double w = (a_over_h - lower->first) / (upper->first - lower->first);
    return (1. - w) * at_radius(geometry, lower->second, pi, gap_over_h) +
           w * at_radius(geometry, upper->second, pi, gap_over_h);
  }

  LubricationCorrection::LubricationCorrection(const CollisionParameters &parameters, const double h,
                                               const double mu, const double dt, const ResolvedResistance &resolved,
                                               const unsigned int dimension)
    : resolved(resolved)
    , dimension(dimension)
    , pair_normal(dimension == 2 ? "pair_normal" : "sphere_pair_normal")
    , wall_normal(dimension == 2 ? "wall_normal" : "sphere_wall_normal")
    , wall_tangential(dimension == 2 ? "wall_tangential" : "sphere_wall_tangential")
    , h(h)
    , mu(mu)
    , activation(parameters.lubrication_activation)
    , shear_activation(std::min(parameters.shear_activation, parameters.lubrication_activation))
    , epsilon_r(parameters.roughness_gap)
    , nu_dt_over_h2(mu * dt / (h * h))
    , dt_over_h(dt / h)
  {
    if (activation > 0.) // else the correction never acts, and needs no table
      {
        pair_radii = tabulated_radii(pair_normal);
        wall_radii = tabulated_radii(wall_normal);
      }
  }

  LubricationCorrection::TabulatedRadii LubricationCorrection::tabulated_radii(const std::string &normal) const
  {
    const auto [lo_n, hi_n] = resolved.radii(normal);
    const auto [lo_s, hi_s] = resolved.radii(wall_tangential);
    return {std::max(lo_n, lo_s), std::min(hi_n, hi_s)};
  }

  double LubricationCorrection::squeeze_form(const double R, const double gap, const double kappa)
  {
    return 3. * std::sqrt(2.) * M_PI * std::pow(R / gap, 1.5) * (1. + kappa * gap / R);
  }

  double LubricationCorrection::shear_form(const double R, const double gap)
  {
    return M_PI * std::sqrt(2. * R / gap);
  }

  double LubricationCorrection::sphere_squeeze_form(const double R, const double beta, const double gap)
  {
    if (!std::isfinite(beta)) // Cox & Brenner's sphere and wall, a = R
      {
        const double L = std::log(R / gap);
        return 6. * M_PI * R * (R / gap + 0.2 * L + gap / R * L / 21.);
      }
    // Jeffrey & Onishi's X^A_11 of the sphere p (a_p = R (1 + beta)/beta), F = 6 pi mu a_p X V
    const double a_p = R * (1. + beta) / beta, xi = 2. * gap / (a_p * (1. + beta)), b3 = std::pow(1. + beta, 3);
    const double g_1 = 2. * beta * beta / b3, g_2 = beta * (1. + 7. * beta + beta * beta) / (5. * b3);
    const double g_3 = (1. + 18. * beta - 29. * beta * beta + 18. * std::pow(beta, 3) + std::pow(beta, 4)) / (42. * b3);
    const double L   = std::log(1. / xi);
    return 6. * M_PI * a_p * (g_1 / xi + g_2 * L + g_3 * xi * L);
  }

  double LubricationCorrection::sphere_shear_form(const double R, const double gap)
  {
    return M_PI * R * std::log(R / gap);
  }

  double LubricationCorrection::squeeze(const Film &film, const double gap) const
  {
    return dimension == 2 ? squeeze_form(film.R, gap, film.kappa) : sphere_squeeze_form(film.R, film.beta, gap);
  }

  double LubricationCorrection::shear(const Film &film, const double gap) const
  {
    return dimension == 2 ? shear_form(film.R, gap) : sphere_shear_form(film.R, gap);
  }

  LubricationCorrection::Coefficients LubricationCorrection::tabulated(const Film &film, const double g,
                                                                       const double g_a, const double g_s,
                                                                       const Motion &motion, const std::string &normal,
                                                                       const double a_eq) const
  {
    Coefficients c;
    // the wall's sliding of a body of the same size: F_t = 2 c_s U for a cylinder, (16/5) c_s U
    // for a sphere (thin_gap_resistance.h), so its table is that multiple of C_s
    const double pi_n = pi(motion.closing), pi_s = pi(motion.sliding);
    const double per_sliding = dimension == 2 ? 0.5 : 5. / 16.;
    auto C_s = [&](const double s) { return per_sliding * resolved(wall_tangential, a_eq / h, pi_s, s / h); };
    auto C_n = [&](const double s) { return resolved(normal, a_eq / h, pi_n, s / h); };
    c.squeeze = mu * ((squeeze(film, g) - squeeze(film, g_a)) - (C_n(g) - C_n(g_a)));
    if (g < g_s)
      c.shear = mu * ((shear(film, g) - shear(film, g_s)) - (C_s(g) - C_s(g_s)));
    return c;
  }

  double LubricationCorrection::calibrated_radius(const double a_eq, const std::string &normal) const
  {
    const auto  &radii = normal == pair_normal ? pair_radii : wall_radii;
    const double lo = radii.smallest, hi = radii.largest, A = a_eq / h;
    const double smallest = std::max(lo / radius_extrapolation, smallest_radius_in_cells);
    if (A < smallest * (1. - 1e-12) || A > hi * radius_extrapolation * (1. + 1e-12))
      {
        char m[600];
        std::snprintf(m, sizeof(m),
                      "collision model = soft contact: the lubrication correction is calibrated for radii of %g to "
                      "%g cells (tabulated %g to %g), this case has %.3g (%s); calibrate it "
                      "(bench/lubrication_calibration --radii-in-cells, then set particles/collisions/lubrication "
                      "calibration table), or set particles/collisions/lubrication activation gap = 0",
                      smallest, hi * radius_extrapolation, lo, hi, A, normal.c_str());
        throw InputError(m);
      }
    return std::clamp(A, lo, hi);
  }

  LubricationCorrection::Coefficients LubricationCorrection::correction(const Film &film, const double gap,
                                                                        const Motion      &motion,
                                                                        const std::string &normal,
                                                                        const double a_eq, const double a_small) const
  {
    Coefficients c;
    // in contact (overlap) the surfaces touch at their asperities and the film has no
    // thickness left to drain: the contact law alone acts there (Kempe & Froehlich 2012,
    // Costa et al. 2015); a film resistance kept through the overlap would overdamp the
    // contact spring (doc/method.md, "Collisions")
    if (!(gap > 0.))
      return c;
    const double g_a = activation * a_small, g_s = shear_activation * a_small;
    const double g   = std::max(gap, epsilon_r * a_small);
    if (!(g < g_a))
      return c;
    const double A = calibrated_radius(a_eq, normal);
    if (A == a_eq / h)
      c = tabulated(film, g, g_a, g_s, motion, normal, a_eq);
    else
      {
        // beyond the table: the tabulated radius s a_eq at the same gap in cells and Pi, from
        // the smaller of the two activation gaps, scaled by the ratio of the thin-gap changes
        const double s = A * h / a_eq, ga = std::min(g_a, s * g_a), gs = std::min(g_s, s * g_s);
        if (!(g < ga))
          return c;
        const Film         at_A = film.scaled(s);
        const Coefficients at   = tabulated(at_A, g, ga, gs, motion, normal, A * h);
        c.squeeze = at.squeeze * (squeeze(film, g) - squeeze(film, ga)) / (squeeze(at_A, g) - squeeze(at_A, ga));
        if (g < gs)
          c.shear = at.shear * (shear(film, g) - shear(film, gs)) / (shear(at_A, g) - shear(at_A, gs));
      }
    // where the resolved part rises faster than the thin-gap form (its noise as the bodies
    // cross the cells), the correction adds nothing: it never removes resistance
    c.squeeze = std::max(c.squeeze, 0.);
    c.shear   = std::max(c.shear, 0.);
    return c;
  }

  LubricationCorrection::Coefficients LubricationCorrection::pair(const double a_p, const double a_q,
                                                                  const double gap, const Motion &motion) const
  {
    const double R = a_p * a_q / (a_p + a_q);
    return correction({R, pair_next_order, a_q / a_p}, gap, motion, pair_normal, 2. * R, std::min(a_p, a_q));
  }

  LubricationCorrection::Coefficients LubricationCorrection::wall(const double a, const double gap,
                                                                  const Motion &motion) const
  {
    return correction({a, wall_next_order, std::numeric_limits<double>::infinity()}, gap, motion, wall_normal, a, a);
  }

  void LubricationCorrection::check_radius(const double a) const
  {
    if (activation > 0.)
      for (const std::string &normal : {pair_normal, wall_normal})
        {
          const double A = calibrated_radius(a, normal), g_a = activation * a * std::min(1., A * h / a);
          for (const std::string &geometry : {normal, wall_tangential})
            resolved(geometry, A, 0., g_a / h);
        }
  }

  double LubricationCorrection::reach(const double a_max) const { return activation * a_max; }
} // namespace dlmfd
