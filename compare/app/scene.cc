// The only translation unit of the front end that sees deal.II: the scene format.
#include "scene.h"

#include <deal.II/base/exceptions.h>
#include <deal.II/base/parameter_handler.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace stripcheck::app
{
  namespace
  {
    using dealii::ParameterHandler;
    using dealii::Patterns::Double;
    using dealii::Patterns::Integer;
    using dealii::Patterns::Selection;

    void declare(ParameterHandler &prm)
    {
      prm.declare_entry("regime", "frictionless",
                        Selection("frictionless|sliding|adhesive|frictional|mindlin"),
                        "Loading regime. frictionless: q = 0. sliding: steady sliding of the "
                        "roller in +x relative to the strip, q = f p everywhere. adhesive: full "
                        "stick during normal loading (incremental). frictional: Coulomb friction "
                        "f during normal loading, stick/slip zones (incremental). mindlin: "
                        "frictional loading, then a tangential force Q = (tangential load ratio) f P.");
      prm.enter_subsection("material");
      prm.declare_entry("poisson ratio", "0.3", Double(),
                        "Poisson ratio nu of roller and strip (same material), 0 <= nu < 0.5.");
      prm.declare_entry("shear modulus", "1", Double(),
                        "Shear modulus mu of roller and strip, > 0, in force/length^2.");
      prm.leave_subsection();
      prm.enter_subsection("geometry");
      prm.declare_entry("roller radius", "1000", Double(), "Roller radius R, > 0, length unit.");
      prm.declare_entry("strip semi-thickness", "1", Double(),
                        "Strip semi-thickness b, > 0 (strip 0 < y < b on a rigid frictionless "
                        "base; equivalently thickness 2b between two rollers).");
      prm.leave_subsection();
      prm.enter_subsection("load");
      prm.declare_entry("b over a", "1", Double(),
                        "Target b/a (a: contact half-width) at the end of normal loading; 0: "
                        "use normal load instead. Exactly one of the two must be > 0.");
      prm.declare_entry("normal load", "0", Double(),
                        "Normal load P per unit length (force/length); 0: use b over a.");
      prm.declare_entry("friction coefficient", "0.2", Double(),
                        "Coulomb friction coefficient f >= 0 (sliding, frictional, mindlin).");
      prm.declare_entry("tangential load ratio", "0", Double(),
                        "Q/(fP), mindlin only: 0 <= Q/(fP) < 1 (1 or more is gross sliding).");
      prm.leave_subsection();
      prm.enter_subsection("bem");
      prm.declare_entry("elements per half-width", "20", Integer(),
                        "S: the BEM uses 2S-1 nodal tractions over -a < x < a, 2 <= S <= 2000.");
      prm.declare_entry("initial b over a", "20", Double(),
                        "History regimes: the b/a at which the incremental march starts "
                        "(there the contact is Hertzian and u_rel is linear in x); must exceed the target.");
      prm.declare_entry("b over a step", "0.01", Double(),
                        "History regimes: relative growth of the contact half-width a per "
                        "load step, 0 < step <= 0.2.");
      prm.leave_subsection();
    }

    // deal.II exception texts carry file/line/function boilerplate; keep the part a user
    // needs ("Additional information"), folded to one line.
    std::string message_of(const dealii::ExceptionBase &e)
    {
      std::string s = e.what();
      const auto  k = s.find("Additional information:");
      if (k != std::string::npos)
        s = s.substr(k + 23);
      std::string out;
      bool        space = false;
      for (char c : s)
        {
          if (c == '\n' || c == ' ' || c == '\t')
            space = !out.empty();
          else
            {
              if (space)
                out += ' ';
              out += c;
              space = false;
            }
        }
      for (const char *tail : {"--------", "Stacktrace:"})
        {
          const auto k2 = out.find(tail);
          if (k2 != std::string::npos)
            out = out.substr(0, k2);
        }
      while (!out.empty() && out.back() == ' ')
        out.pop_back();
      return out;
    }

    std::string fmt(double v)
    {
      std::ostringstream s;
      s << v;
      return s.str();
    }

    void require(bool ok, const std::string &entry, const std::string &value, const std::string &rule)
    {
      if (!ok)
        throw InputError("entry '" + entry + "' = " + value + ": " + rule);
    }

    void apply_override(ParameterHandler &prm, const std::string &assignment)
    {
      const auto eq = assignment.find('=');
      if (eq == std::string::npos)
        throw InputError("--set '" + assignment + "': must have the form \"path/entry=value\"");
      auto trim = [](std::string t) {
        const auto b = t.find_first_not_of(" \t");
        const auto e = t.find_last_not_of(" \t");
        return b == std::string::npos ? std::string() : t.substr(b, e - b + 1);
      };
      const std::string path  = trim(assignment.substr(0, eq));
      const std::string value = trim(assignment.substr(eq + 1));
      std::vector<std::string> parts;
      std::stringstream        ss(path);
      for (std::string item; std::getline(ss, item, '/');)
        parts.push_back(trim(item));
      unsigned int depth = 0;
      try
        {
          for (std::size_t i = 0; i + 1 < parts.size(); ++i, ++depth)
            prm.enter_subsection(parts[i]);
          prm.set(parts.back(), value);
        }
      catch (const dealii::ExceptionBase &e)
        {
          for (; depth > 0; --depth)
            prm.leave_subsection();
          throw InputError("--set '" + assignment + "': " + message_of(e));
        }
      for (; depth > 0; --depth)
        prm.leave_subsection();
    }
  } // namespace

  Scene read_scene(const std::string &file, const std::vector<std::string> &overrides)
  {
    if (!std::filesystem::is_regular_file(file))
      throw InputError("scene file '" + file + "': does not exist or is not a file");
    ParameterHandler prm;
    declare(prm);
    try
      {
        prm.parse_input(file, "", false, false);
      }
    catch (const dealii::ExceptionBase &e)
      {
        throw InputError("scene '" + file + "': " + message_of(e));
      }
    for (const auto &o : overrides)
      apply_override(prm, o);

    Scene s;
    s.name   = std::filesystem::path(file).stem().string();
    s.regime = prm.get("regime");
    prm.enter_subsection("material");
    s.poisson_ratio = prm.get_double("poisson ratio");
    s.shear_modulus = prm.get_double("shear modulus");
    prm.leave_subsection();
    prm.enter_subsection("geometry");
    s.roller_radius        = prm.get_double("roller radius");
    s.strip_semi_thickness = prm.get_double("strip semi-thickness");
    prm.leave_subsection();
    prm.enter_subsection("load");
    s.b_over_a              = prm.get_double("b over a");
    s.normal_load           = prm.get_double("normal load");
    s.friction_coefficient  = prm.get_double("friction coefficient");
    s.tangential_load_ratio = prm.get_double("tangential load ratio");
    prm.leave_subsection();
    prm.enter_subsection("bem");
    const long S          = prm.get_integer("elements per half-width");
    s.initial_b_over_a    = prm.get_double("initial b over a");
    s.b_over_a_step       = prm.get_double("b over a step");
    prm.leave_subsection();

    auto finite = [](double v) { return std::isfinite(v); };
    require(finite(s.poisson_ratio) && s.poisson_ratio >= 0.0 && s.poisson_ratio < 0.5,
            "material/poisson ratio", fmt(s.poisson_ratio), "must satisfy 0 <= nu < 0.5");
    require(finite(s.shear_modulus) && s.shear_modulus > 0.0, "material/shear modulus",
            fmt(s.shear_modulus), "must be > 0");
    require(finite(s.roller_radius) && s.roller_radius > 0.0, "geometry/roller radius",
            fmt(s.roller_radius), "must be > 0");
    require(finite(s.strip_semi_thickness) && s.strip_semi_thickness > 0.0,
            "geometry/strip semi-thickness", fmt(s.strip_semi_thickness), "must be > 0");
    require(finite(s.b_over_a) && s.b_over_a >= 0.0, "load/b over a", fmt(s.b_over_a), "must be >= 0");
    require(finite(s.normal_load) && s.normal_load >= 0.0, "load/normal load", fmt(s.normal_load),
            "must be >= 0");
    require(!(s.b_over_a > 0.0 && s.normal_load > 0.0), "load/normal load", fmt(s.normal_load),
            "must be 0 when load/b over a (= " + fmt(s.b_over_a) + ") is > 0: give one of the two");
    require(s.b_over_a > 0.0 || s.normal_load > 0.0, "load/b over a", fmt(s.b_over_a),
            "one of load/b over a and load/normal load must be > 0");
    require(s.b_over_a == 0.0 || (s.b_over_a >= 0.01 && s.b_over_a <= 1e6), "load/b over a",
            fmt(s.b_over_a), "must lie in [0.01, 1e6], the range over which the strip kernels are verified");
    require(finite(s.friction_coefficient) && s.friction_coefficient >= 0.0,
            "load/friction coefficient", fmt(s.friction_coefficient), "must be >= 0");
    require(finite(s.tangential_load_ratio) && s.tangential_load_ratio >= 0.0,
            "load/tangential load ratio", fmt(s.tangential_load_ratio), "must be >= 0");
    if (s.regime == "mindlin")
      require(s.tangential_load_ratio < 1.0, "load/tangential load ratio", fmt(s.tangential_load_ratio),
              "Q/(fP) >= 1 is gross sliding, not a Mindlin problem: use regime = sliding, or a ratio < 1");
    if (s.regime == "frictional" || s.regime == "mindlin")
      require(s.friction_coefficient > 0.0, "load/friction coefficient", fmt(s.friction_coefficient),
              "must be > 0 for regime " + s.regime + " (f = 0 is the frictionless regime)");
    require(S >= 2 && S <= 2000, "bem/elements per half-width", std::to_string(S), "must satisfy 2 <= S <= 2000");
    s.elements_per_half_width = static_cast<unsigned int>(S);
    require(finite(s.b_over_a_step) && s.b_over_a_step > 0.0 && s.b_over_a_step <= 0.2,
            "bem/b over a step", fmt(s.b_over_a_step), "must satisfy 0 < step <= 0.2");
    require(finite(s.initial_b_over_a) && s.initial_b_over_a > 0.0 && s.initial_b_over_a <= 1e6,
            "bem/initial b over a", fmt(s.initial_b_over_a), "must satisfy 0 < value <= 1e6");
    if (s.b_over_a > 0.0 && (s.regime == "adhesive" || s.regime == "frictional" || s.regime == "mindlin"))
      require(s.initial_b_over_a > s.b_over_a, "bem/initial b over a", fmt(s.initial_b_over_a),
              "must exceed the target load/b over a (= " + fmt(s.b_over_a) + "): the march goes down in b/a");

    std::ostringstream out;
    prm.print_parameters(out, ParameterHandler::PRM);
    s.resolved_prm = out.str();
    return s;
  }

  std::string default_scene_text()
  {
    ParameterHandler prm;
    declare(prm);
    std::ostringstream out;
    out << "# stripcheck scene: every entry with its default, allowed values and meaning.\n";
    prm.print_parameters(out, ParameterHandler::OutputStyle(ParameterHandler::PRM |
                                                            ParameterHandler::KeepDeclarationOrder));
    return out.str();
  }
} // namespace stripcheck::app
