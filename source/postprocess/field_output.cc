#include <dlmfd/postprocess/field_output.h>

#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/data_postprocessor.h>

#include <fstream>
#include <type_traits>

namespace dlmfd
{
  namespace
  {
    /// The vorticity curl u from the velocity gradient: in 2D the scalar
    /// omega = dv/dx - du/dy, in 3D a vector.
    template <int dim>
    class Vorticity
      : public std::conditional_t<dim == 2, DataPostprocessorScalar<dim>, DataPostprocessorVector<dim>>
    {
    public:
      Vorticity()
        : std::conditional_t<dim == 2, DataPostprocessorScalar<dim>, DataPostprocessorVector<dim>>("vorticity",
                                                                                                    update_gradients)
      {}
      void evaluate_vector_field(const DataPostprocessorInputs::Vector<dim> &inputs,
                                 std::vector<Vector<double>> &computed) const override
      {
        for (unsigned int q = 0; q < inputs.solution_gradients.size(); ++q)
          {
            const auto &g = inputs.solution_gradients[q]; // g[i][j] = d u_i / d x_j
            if constexpr (dim == 2)
              computed[q](0) = g[1][0] - g[0][1];
            else
              for (unsigned int i = 0; i < 3; ++i)
                {
                  const unsigned int j = (i + 1) % 3, k = (i + 2) % 3;
                  computed[q](i) = g[k][j] - g[j][k];
                }
          }
      }
    };
  } // namespace

  template <int dim>
  FieldOutput<dim>::FieldOutput(const std::string &directory, const std::string &basename,
                                MPI_Comm comm)
    : directory(directory)
    , basename(basename)
    , comm(comm)
  {}

  template <int dim>
  void FieldOutput<dim>::write(const unsigned int step, const double time, const FlowDiscretisation<dim> &flow,
                               const TemperatureDiscretisation<dim> &temperature)
  {
    DataOut<dim> data_out;
    data_out.attach_triangulation(flow.velocity_dof_handler().get_triangulation());
    const std::vector<std::string> u_names(dim, "velocity");
    const std::vector<DataComponentInterpretation::DataComponentInterpretation> u_kind(
      dim, DataComponentInterpretation::component_is_part_of_vector);
    data_out.add_data_vector(flow.velocity_dof_handler(), flow.velocity(), u_names, u_kind);
    const Vorticity<dim> vorticity;
    data_out.add_data_vector(flow.velocity_dof_handler(), flow.velocity(), vorticity);
    data_out.add_data_vector(flow.pressure_dof_handler(), flow.pressure(),
                             std::vector<std::string>{"pressure"});
    data_out.add_data_vector(temperature.dof_handler(), temperature.temperature(),
                             std::vector<std::string>{"temperature"});
    const auto &tria = flow.velocity_dof_handler().get_triangulation();
    Vector<float> rank(tria.n_active_cells());
    rank = static_cast<float>(tria.locally_owned_subdomain());
    data_out.add_data_vector(rank, "mpi_rank");
    data_out.build_patches();

    DataOutBase::VtkFlags flags;
    flags.time  = time;
    flags.cycle = step;
    data_out.set_flags(flags);
    const std::string record =
      data_out.write_vtu_with_pvtu_record(directory + "/", basename, step, comm, 6);

    series.emplace_back(time, record);
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      {
        std::ofstream pvd(directory + "/" + basename + ".pvd");
        DataOutBase::write_pvd_record(pvd, series);
      }
  }

  template class FieldOutput<2>;
  template class FieldOutput<3>;
} // namespace dlmfd
