#include <dlmfd/postprocess/csv_table.h>

#include <deal.II/base/exceptions.h>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

using namespace dlmfd;

TEST(CsvTable, WritesHeaderAndFlushedRows)
{
  {
    CsvTable table("table.csv", {"time", "value"}, MPI_COMM_WORLD);
    table.add_row({0.5, 1.25e-13});
    // flushed: readable while the table is still open
    std::ifstream in("table.csv");
    std::string   header, row;
    std::getline(in, header);
    std::getline(in, row);
    EXPECT_EQ(header, "time,value");
    EXPECT_EQ(row, "0.5,1.25e-13");
    EXPECT_THROW(table.add_row({1.}), dealii::ExceptionBase);
  }
}

TEST(CsvTable, UnwritableFileIsAnError)
{
  EXPECT_ANY_THROW(CsvTable("/nonexistent/dir/table.csv", {"a"}, MPI_COMM_WORLD));
}
