#include <dlmfd/core/expression.h>
#include <dlmfd/core/input_error.h>
#include <dlmfd/core/parameters.h>

#include <gtest/gtest.h>

#include <fstream>

using namespace dlmfd;

namespace
{
  std::string write_file(const std::string &name, const std::string &text)
  {
    std::ofstream(name) << text;
    return name;
  }

  /// The message of the InputError that reading @p file with @p overrides throws.
  std::string input_error(const std::string &file, const std::vector<std::string> &overrides = {})
  {
    ParameterHandler prm;
    try
      {
        read_parameters(prm, file, overrides);
      }
    catch (const InputError &e)
      {
        return e.what();
      }
    return "no error";
  }

  const char *cavity = "subsection geometry\n"
                       "  set length = 2\n"
                       "  set cells per unit length = 16\n"
                       "end\n"
                       "subsection physics\n"
                       "  set Reynolds number = 10  # comment\n"
                       "  set gravity direction = 1, 0\n"
                       "end\n"
                       "subsection boundary conditions\n"
                       "  subsection top\n"
                       "    set velocity = moving wall\n"
                       "    set wall velocity = 1, 0\n"
                       "  end\n"
                       "end\n";
} // namespace

TEST(InputError, OneLineCollapsesWhitespace)
{
  EXPECT_EQ(one_line("  Line <3>:\n    The entry\n\tvalue  x \n"), "Line <3>: The entry value x");
  EXPECT_EQ(one_line(""), "");
}

TEST(InputError, FindEntryLineFollowsSubsections)
{
  const auto file = write_file("find_entry.prm", cavity);
  EXPECT_EQ(find_entry_line(file, {"geometry"}, "length"), 2u);
  EXPECT_EQ(find_entry_line(file, {"physics"}, "Reynolds number"), 6u);
  EXPECT_EQ(find_entry_line(file, {"boundary conditions", "top"}, "wall velocity"), 12u);
  EXPECT_EQ(find_entry_line(file, {"physics"}, "length"), 0u);
}

TEST(Parameters, ReadsFileAndDefaults)
{
  ParameterHandler prm;
  const Parameters p = read_parameters(prm, write_file("good.prm", cavity), {});
  EXPECT_DOUBLE_EQ(p.geometry.length, 2.);
  EXPECT_EQ(p.geometry.n_cells_x(), 32u);
  EXPECT_EQ(p.geometry.n_cells_y(), 16u);
  EXPECT_DOUBLE_EQ(p.physics.reynolds, 10.);
  EXPECT_DOUBLE_EQ(p.physics.peclet, 1.); // default
  EXPECT_DOUBLE_EQ(p.physics.gravity_direction[0], 1.);
  EXPECT_EQ(p.boundary.sides[static_cast<unsigned>(Side::top)].velocity, SideCondition::Velocity::moving_wall);
  EXPECT_DOUBLE_EQ(p.boundary.sides[static_cast<unsigned>(Side::top)].wall_velocity[0], 1.);
  EXPECT_EQ(p.boundary.sides[static_cast<unsigned>(Side::left)].velocity, SideCondition::Velocity::no_slip);
  EXPECT_EQ(p.fe.quadrature, FiniteElementParameters::Quadrature::gauss);
}

TEST(Parameters, GravityDirectionIsAUnitVector)
{
  ParameterHandler prm;
  const Parameters p = read_parameters(prm, write_file("gravity.prm", cavity), {"physics/gravity direction=0, -9.81"});
  EXPECT_NEAR(p.physics.gravity_direction[0], 0., 1e-15);
  EXPECT_NEAR(p.physics.gravity_direction[1], -1., 1e-15);
  EXPECT_NE(input_error(write_file("gravity0.prm", cavity), {"physics/gravity direction=0, 0"}).find("gravity direction"),
            std::string::npos);
}

TEST(Parameters, GeometryContainsDiskAndSeparation)
{
  GeometryParameters g;
  g.length = 2;
  g.height = 1;
  EXPECT_TRUE(g.contains_ball(Point<2>(1, 0.5), 0.4));
  EXPECT_FALSE(g.contains_ball(Point<2>(0.3, 0.5), 0.4));
  EXPECT_FALSE(g.contains_ball(Point<2>(1, 0.5), 0.5)); // touching is outside
  EXPECT_NEAR(g.separation(Point<2>(0.1, 0), Point<2>(1.9, 0))[0], 1.8, 1e-15);
  g.periodic_in_x = true;
  EXPECT_TRUE(g.contains_ball(Point<2>(0.1, 0.5), 0.4)); // wraps in x
  EXPECT_NEAR(g.separation(Point<2>(0.1, 0), Point<2>(1.9, 0))[0], -0.2, 1e-15);
}

TEST(Parameters, OverridesApplyInOrder)
{
  ParameterHandler prm;
  const Parameters p = read_parameters(prm, write_file("good.prm", cavity),
                                       {"physics/Reynolds number=20", "physics/Reynolds number = 30",
                                        "boundary conditions/left/temperature=dirichlet"});
  EXPECT_DOUBLE_EQ(p.physics.reynolds, 30.);
  EXPECT_EQ(p.boundary.sides[0].temperature, SideCondition::Temperature::dirichlet);
}

TEST(Parameters, ErrorsNameFileLineAndEntry)
{
  const auto bad_value = write_file("bad_value.prm", "subsection physics\n  set Peclet number = -3\nend\n");
  const auto msg       = input_error(bad_value);
  EXPECT_NE(msg.find("bad_value.prm"), std::string::npos) << msg;
  EXPECT_NE(msg.find("Line <2>"), std::string::npos) << msg;
  EXPECT_NE(msg.find("Peclet number"), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;

  const auto misspelled = write_file("misspelled.prm", "subsection time\n  set time stepp = 1\nend\n");
  EXPECT_NE(input_error(misspelled).find("time stepp"), std::string::npos);

  const auto selection = write_file("selection.prm", "subsection finite element\n  set quadrature = simpson\nend\n");
  EXPECT_NE(input_error(selection).find("simpson"), std::string::npos);

  const auto vector = write_file("vector.prm", "subsection physics\n  set gravity direction = 0\nend\n");
  EXPECT_NE(input_error(vector).find("gravity direction"), std::string::npos);

  const auto zero_g = write_file("zero_g.prm", "subsection physics\n  set gravity direction = 0, 0\nend\n");
  const auto m      = input_error(zero_g);
  EXPECT_NE(m.find("zero_g.prm:2"), std::string::npos) << m;
  EXPECT_NE(m.find("physics/gravity direction"), std::string::npos) << m;

  const auto short_run = write_file("short.prm", "subsection time\n  set time step = 1\n  set end time = 0.5\nend\n");
  EXPECT_NE(input_error(short_run).find("time/end time"), std::string::npos);

  EXPECT_NE(input_error("does_not_exist.prm").find("cannot open"), std::string::npos);
  EXPECT_NE(input_error(write_file("good.prm", cavity), {"no equals sign"}).find("subsection/entry=value"),
            std::string::npos);
  EXPECT_NE(input_error(write_file("good.prm", cavity), {"nosuch/entry=1"}).find("nosuch"), std::string::npos);
}

TEST(Expression, ParsesAndRejects)
{
  auto f = make_function<2>("x + 2*y; pi*t", 2, "test/entry");
  f->set_time(2.);
  EXPECT_DOUBLE_EQ(f->value(Point<2>(1., 3.), 0), 7.);
  EXPECT_DOUBLE_EQ(f->value(Point<2>(1., 3.), 1), 2 * M_PI);
  EXPECT_THROW(make_function<2>("x +* y", 1, "test/entry"), InputError);
  EXPECT_THROW(make_function<2>("x; y", 1, "test/entry"), InputError);
  try
    {
      make_function<2>("unknown(x)", 1, "sources/heat source");
    }
  catch (const InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("sources/heat source"), std::string::npos);
    }
}
