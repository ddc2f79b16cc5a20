#include <dlmfd/core/input_error.h>
#include <dlmfd/postprocess/csv_table.h>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

using namespace dlmfd;

namespace
{
  std::vector<std::string> lines_of(const std::string &file)
  {
    std::ifstream            in(file);
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);)
      lines.push_back(l);
    return lines;
  }
} // namespace

TEST(CsvTable, WritesHeaderAndFlushedRowsByName)
{
  CsvTable table("table.csv", {"time", "value"}, MPI_COMM_WORLD);
  // the order of the names in a row does not matter: the header's does
  table.add_row({{"value", 1.25e-13}, {"time", 0.5}});
  // flushed: readable while the table is still open
  const auto lines = lines_of("table.csv");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], "time,value");
  EXPECT_EQ(lines[1], "0.5,1.25e-13");
  // a row must name every column once, and nothing else
  EXPECT_THROW(table.add_row({{"time", 1.}}), RunError);
  EXPECT_THROW(table.add_row({{"time", 1.}, {"value", 2.}, {"other", 3.}}), RunError);
  EXPECT_THROW(table.add_row({{"time", 1.}, {"valeu", 2.}}), RunError);
}

TEST(CsvTable, ResumedTableDropsTheRowsAfterTheCheckpoint)
{
  {
    CsvTable table("resumed.csv", {"step", "x"}, MPI_COMM_WORLD);
    for (unsigned int step = 10; step <= 40; step += 10)
      table.add_row({{"step", double(step)}, {"x", step / 10.}});
  }
  {
    // a kill cut the last row short
    std::ofstream append("resumed.csv", std::ios::app);
    append << "50,";
  }
  {
    CsvTable table("resumed.csv", {"step", "x"}, MPI_COMM_WORLD, 20);
    table.add_row({{"step", 30.}, {"x", -3.}});
  }
  const auto lines = lines_of("resumed.csv");
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], "step,x");
  EXPECT_EQ(lines[1], "10,1");
  EXPECT_EQ(lines[2], "20,2");
  EXPECT_EQ(lines[3], "30,-3");
}

TEST(CsvTable, ResumedTableMustHaveTheSameColumns)
{
  {
    CsvTable table("other.csv", {"step", "x"}, MPI_COMM_WORLD);
  }
  EXPECT_THROW(CsvTable("other.csv", {"step", "y"}, MPI_COMM_WORLD, 0), RunError);
  EXPECT_THROW(CsvTable("no_such_table.csv", {"step", "x"}, MPI_COMM_WORLD, 0), RunError);
}

TEST(CsvTable, UnwritableFileIsAnError)
{
  EXPECT_THROW(CsvTable("/nonexistent/dir/table.csv", {"a"}, MPI_COMM_WORLD), RunError);
}
