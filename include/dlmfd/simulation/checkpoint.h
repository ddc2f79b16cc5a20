// Checkpoints of a run, in its output directory: checkpoint-<step>/ holds
//
//   mesh, mesh_fixed.data, mesh.info  the p4est mesh with every field time
//                                     level attached (Triangulation::save,
//                                     parallel::distributed::SolutionTransfer),
//                                     readable on any number of ranks;
//   state.txt                         the replicated state (particles,
//                                     multipliers, solid temperatures, output
//                                     series, timers) as named records
//                                     (core/state_archive.h);
//   checkpoint.txt                    step, time, the run's parameters and the
//                                     size and CRC-32 of every other file,
//                                     written last.
//
// A checkpoint is written into checkpoint-<step>.tmp/ and renamed when
// complete, so that a run killed while writing leaves the previous
// checkpoints intact; the newest two are kept. A resumed run takes the
// newest checkpoint that is complete and whose files match their sizes and
// checksums, and refuses parameters that would change the state.
#pragma once

#include <dlmfd/core/discretisation.h>
#include <dlmfd/core/state_archive.h>
#include <dlmfd/mesh/fluid_mesh.h>

#include <functional>
#include <string>
#include <vector>

namespace dlmfd
{
  /// Where a run stands: what a checkpoint records besides the state.
  struct CheckpointHeader
  {
    unsigned int step      = 0;
    double       time      = 0.;
    double       wall_time = 0.; // of the run so far, resumed segments included
    unsigned int ranks     = 1;
    std::string  directory;          // the checkpoint's directory (when found)
    std::vector<std::string> fields; // the names of the field vectors it holds, in order
  };

  /// The first parameter entry ("subsection/entry = value") of @p saved that
  /// @p current changes and that would change the state, or "" if none: a
  /// resumed run may change the end time, the output interval, the
  /// steady-state tolerance, the checkpoint intervals and the output entries.
  /// An entry the checkpoint does not know (one that a later version of the
  /// code declared) passes if @p current has it at its value in @p defaults.
  std::string changed_state_entry(const std::vector<std::string> &saved, const std::vector<std::string> &current,
                                  const std::vector<std::string> &defaults = {});

  template <int dim>
  class Checkpoint
  {
  public:
    Checkpoint(const std::string &output_directory, MPI_Comm comm);

    /// Writes checkpoint-<header.step> (collective) with the fields and the
    /// replicated state that @p write_state writes, then removes all but the
    /// newest two checkpoints. Returns the directory.
    std::string write(const CheckpointHeader &header, const std::vector<std::string> &parameter_entries,
                      const FluidMesh<dim> &mesh, const std::vector<StateVector<dim>> &fields,
                      const std::function<void(StateWriter &)> &write_state) const;

    /// The newest readable checkpoint of the output directory. An unreadable
    /// newer one (incomplete, truncated, changed) is renamed to
    /// checkpoint-<step>.unreadable with a line on stdout. Throws RunError
    /// (one line) if there is none, and if the parameters change an entry
    /// that would change the state (changed_state_entry()).
    CheckpointHeader find(const std::vector<std::string> &parameter_entries) const;

    /// Loads the saved partition with the fields attached into @p mesh,
    /// before any DoFs are distributed.
    static void load_mesh(const CheckpointHeader &header, FluidMesh<dim> &mesh);
    /// After the DoFs are distributed: the field vectors, in the order and
    /// with the names they were written with.
    static void load_fields(const CheckpointHeader &header, const std::vector<StateVector<dim>> &fields);
    /// The replicated state.
    static StateReader open_state(const CheckpointHeader &header);

  private:
    /// The checkpoint in @p directory if it is complete and intact; throws
    /// RunError saying what is wrong otherwise.
    CheckpointHeader read_header(const std::string &directory, std::vector<std::string> &parameter_entries) const;

    std::string output_directory;
    MPI_Comm    comm;
  };
} // namespace dlmfd
