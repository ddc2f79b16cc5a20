# Command-line behaviour of the dlmfd executable: bad input ends with one
# line on stderr naming the problem and exit code 1; results do not depend
# on the number of MPI ranks.
set(_expect ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh)
set(_dir ${CMAKE_CURRENT_SOURCE_DIR})
macro(dlmfd_cli_error_test name expected)
  add_test(NAME cli.${name} COMMAND bash ${_expect} $<TARGET_FILE:dlmfd> "${expected}" -- ${ARGN})
endmacro()
dlmfd_cli_error_test(malformed_prm "malformed.prm|Line <2>|this line is not a parameter statement" ${_dir}/malformed.prm)
dlmfd_cli_error_test(unknown_entry "unknown_entry.prm|Line <2>|Reynold number" ${_dir}/unknown_entry.prm)
dlmfd_cli_error_test(out_of_range "out_of_range.prm|Line <3>|time step|-0.5" ${_dir}/out_of_range.prm)
dlmfd_cli_error_test(wrong_type "wrong_type.prm|Line <2>|time step|fast" ${_dir}/wrong_type.prm)
dlmfd_cli_error_test(inconsistent_mesh "inconsistent.prm:2|geometry/length|whole number" ${_dir}/inconsistent.prm)
dlmfd_cli_error_test(unknown_subsection "unknown_subsection.prm|Line <1>|nonsense" ${_dir}/unknown_subsection.prm)
dlmfd_cli_error_test(fd_periodic_in_y "heated_cavity_ra1e3.prm|geometry/periodic in y|periodic in x only"
  --set "discretisation=finite difference" --set "geometry/periodic in y=true" ${_dir}/../../prm/heated_cavity_ra1e3.prm)
dlmfd_cli_error_test(fluctuations_need_thermal_energy "fluctuating_fluid.prm|particles/brownian motion/thermal energy|needs k_B T"
  --set "particles/brownian motion/thermal energy=0" ${_dir}/../../prm/fluctuating_fluid.prm)
dlmfd_cli_error_test(brownian_needs_free_particles "nanofluid.prm|particles/brownian motion/brownian model|needs free particles"
  --set "particles/motion=fixed" ${_dir}/../../prm/nanofluid.prm)
dlmfd_cli_error_test(impulse_needs_free_particles "brownian_particle.prm|particles/impulse|needs free particles"
  --set "particles/motion=fixed" --set "particles/impulse=0.001, 0" ${_dir}/../../prm/brownian_particle.prm)
dlmfd_cli_error_test(bad_expression "sources/heat source|sin(x" ${_dir}/bad_expression.prm)
dlmfd_cli_error_test(wall_temperature_in_time "boundary conditions/left/wall temperature|must not depend on t"
  --set "boundary conditions/left/wall temperature=1 + t" ${_dir}/../../prm/heated_cavity_ra1e3.prm)
dlmfd_cli_error_test(bad_wall_temperature "boundary conditions/left/wall temperature|1 + "
  --set "boundary conditions/left/wall temperature=1 + " ${_dir}/../../prm/heated_cavity_ra1e3.prm)
dlmfd_cli_error_test(missing_file "no_such_file.prm|cannot open" ${_dir}/no_such_file.prm)
dlmfd_cli_error_test(set_unknown_entry "--set|physics/Reynold number" --set "physics/Reynold number=3" ${_dir}/../../prm/heated_cavity_ra1e3.prm)
dlmfd_cli_error_test(set_out_of_range "--set|time/time step|-1" --set "time/time step=-1" ${_dir}/../../prm/heated_cavity_ra1e3.prm)
dlmfd_cli_error_test(unknown_option "--frobnicate" --frobnicate)
# 3D: the finite-difference path and the paper's collision forces are 2D so far; a 3D particle has three
# coordinates; a third vector component belongs to 3D
dlmfd_cli_error_test(fd_in_3d "heated_cube_ra1e4.prm|discretisation|finite-difference path is 2D"
  --set "discretisation=finite difference" ${_dir}/../../prm/heated_cube_ra1e4.prm)
dlmfd_cli_error_test(collisions_in_3d "particles/collisions/collision model|cylinder forms of 2D|in 3D use soft contact"
  --set "particles/particles=0.5, 0.5, 0.5, 0.1" --set "particles/collisions/collision model=lubrication"
  ${_dir}/../../prm/heated_cube_ra1e4.prm)
dlmfd_cli_error_test(solid_conduction_in_3d "particles/solid conduction|fluid gradient|2D so far|in 3D use solid mesh"
  --set "particles/solid conduction=fluid gradient" ${_dir}/../../prm/effective_conductivity_sphere.prm)
dlmfd_cli_error_test(particle_fields_in_3d "particles/particles|expected x, y, z, radius|got 3"
  --set "particles/particles=0.5, 0.5, 0.1" ${_dir}/../../prm/heated_cube_ra1e4.prm)
dlmfd_cli_error_test(third_component_in_2d "physics/gravity direction|a third component needs dimension = 3"
  --set "physics/gravity direction=0, -1, 1" ${_dir}/../../prm/heated_cavity_ra1e3.prm)
dlmfd_cli_error_test(periodic_in_z_in_2d "geometry/periodic in z|needs dimension = 3"
  --set "geometry/periodic in z=true" ${_dir}/../../prm/heated_cavity_ra1e3.prm)
# soft contact with a particle of 1.5 cells in radius (the lubrication correction is calibrated for 4 to 16 and
# carried to 3 to 32): the run stops at the start, before any pair comes near, naming the bench that calibrates it
dlmfd_cli_error_test(soft_contact_radius_outside_calibration "soft contact|radii of 3 to 32 cells|has 1.5|bench/lubrication_calibration"
  --set "geometry/cells per unit length=3" --set "output/write vtu=false"
  --set "output/output directory=${CMAKE_CURRENT_BINARY_DIR}/radius_outside" ${_dir}/../../prm/wall_collision.prm)
# a calibration table of one's own that cannot be read, or is not one
dlmfd_cli_error_test(lubrication_table_missing "lubrication calibration table|cannot read|no_such_table.csv"
  --set "particles/collisions/lubrication calibration table=${_dir}/no_such_table.csv" --set "output/write vtu=false"
  --set "output/output directory=${CMAKE_CURRENT_BINARY_DIR}/table_missing" ${_dir}/../../prm/wall_collision.prm)
dlmfd_cli_error_test(lubrication_table_malformed "lubrication calibration table|malformed_lubrication_table.csv|resolved lubrication table|pair_normal,8,0.01,one,13.0|is not"
  --set "particles/collisions/lubrication calibration table=${_dir}/malformed_lubrication_table.csv"
  --set "output/write vtu=false" --set "output/output directory=${CMAKE_CURRENT_BINARY_DIR}/table_malformed"
  ${_dir}/../../prm/wall_collision.prm)
dlmfd_cli_error_test(unstable_run "not finite|reduce the time step" --set "time/time step=0.05" --set "output/write vtu=false"
  --set "output/output directory=${CMAKE_CURRENT_BINARY_DIR}/unstable" ${_dir}/../../prm/heated_cavity_ra1e5.prm)

add_test(NAME cli.help COMMAND bash -c "$<TARGET_FILE:dlmfd> --help | grep -q 'set Reynolds number *= 1' && $<TARGET_FILE:dlmfd> --print-parameters | grep -q 'Re = rho_f U_c L_c / eta'")

# 1 rank vs 2 ranks: a short Ra = 1e5 cavity transient with tight solver tolerances
add_test(NAME cli.rank_independence
  COMMAND bash ${_dir}/rank_independence.sh $<TARGET_FILE:dlmfd> ${DEAL_II_MPIEXEC}
    ${_dir}/../../prm/heated_cavity_ra1e5.prm ${CMAKE_CURRENT_BINARY_DIR}/rank_independence
    --set "geometry/cells per unit length=32" --set "time/end time=0.02" --set "time/output interval=20"
    --set "linear solvers/velocity tolerance=1e-13" --set "linear solvers/pressure tolerance=1e-12"
    --set "linear solvers/temperature tolerance=1e-13" --set "output/write vtu=false")
set_tests_properties(cli.rank_independence PROPERTIES PROCESSORS 2)

# particles: outside the box, overlapping, malformed, missing particle file
dlmfd_cli_error_test(particle_outside "particle_outside.prm|particle 0|not inside the box" ${_dir}/particle_outside.prm)
dlmfd_cli_error_test(overlapping_particles "overlapping_particles.prm|particle 1|overlaps particle 0" ${_dir}/overlapping_particles.prm)
dlmfd_cli_error_test(short_particle "short_particle.prm|particles/particles|3 to 7 numbers" ${_dir}/short_particle.prm)
dlmfd_cli_error_test(random_suspension_too_dense "random suspension/area fraction|could place only|random sequential placement"
  --set "particles/random suspension/number of particles=0" --set "particles/random suspension/area fraction=0.65"
  ${_dir}/../../prm/particle_scaling.prm)
dlmfd_cli_error_test(random_suspension_both "random suspension/area fraction|number of particles|not both"
  --set "particles/random suspension/area fraction=0.2" ${_dir}/../../prm/particle_scaling.prm)
dlmfd_cli_error_test(collision_model_unknown "collision model|elastic" --set "particles/collisions/collision model=elastic"
  ${_dir}/../../prm/particle_scaling.prm)
dlmfd_cli_error_test(missing_particle_file "particles/particle file|no_such_particles.txt" ${_dir}/missing_particle_file.prm)

# moving particles: one driven into the bottom wall, one that a too large time step lets jump cells
dlmfd_cli_error_test(particle_leaves_box "particle 0|left the box|at t = " --set "geometry/cells per unit length=8"
  --set "particles/particles=2, 0.65, 0.5, 0, -1" --set "particles/motion=prescribed" --set "time/end time=3"
  --set "output/output directory=${CMAKE_CURRENT_BINARY_DIR}/leaves_box" ${_dir}/../../prm/settling_stokes.prm)
dlmfd_cli_error_test(particles_overlap "particles 0 and 1 overlap|at t = |collision forces act on free particles only"
  --set "geometry/cells per unit length=8" --set "time/time step=0.1" --set "time/end time=10.5"
  --set "output/output directory=${CMAKE_CURRENT_BINARY_DIR}/overlap" ${_dir}/../../prm/squeeze.prm)
dlmfd_cli_error_test(particle_too_fast "particle 0 moved|one cell|reduce the time step" --set "geometry/cells per unit length=8"
  --set "physics/Froude number=1e5" --set "time/end time=1"
  --set "output/output directory=${CMAKE_CURRENT_BINARY_DIR}/too_fast" ${_dir}/../../prm/settling_stokes.prm)

# a run with particles writes the fluid and the Lagrangian-mesh series and its tables
add_test(NAME cli.particle_output
  COMMAND bash -c "rm -rf out && $<TARGET_FILE:dlmfd> --set 'geometry/cells per unit length=16' --set 'time/time step=4e-5' --set 'time/end time=0.0004' --set 'time/output interval=5' --set 'output/output directory=out' ${_dir}/../../prm/eccentric_cylinder.prm > /dev/null && for f in fluid.pvd fluid_000010.pvtu particle_disks.pvd particle_disks_000010.vtu particle_surfaces.pvd particle_surfaces_000010.vtu particles.csv statistics.csv wall_nusselt.csv timing.csv; do test -s out/$f || { echo missing out/$f; exit 1; }; done && grep -q 'particle_surfaces_000010.vtu' out/particle_surfaces.pvd && test $(wc -l < out/particles.csv) -eq 3"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# solid temperature: the coupled scheme where its Uzawa iteration cannot converge
# ((rho_r c_pr - 1)(k_r - 1) < 0), the simple scheme where its explicit multiplier is unstable
dlmfd_cli_error_test(coupled_scheme_negative_diffusion "solid temperature scheme|coupled scheme needs|use solid temperature scheme = coupled primal"
  --set "particles/conductivity ratio=0.5" ${_dir}/../../prm/catalyst_particle.prm)
dlmfd_cli_error_test(coupled_primal_finite_difference "solid temperature scheme|coupled primal is implemented for the finite element"
  --set "particles/solid temperature scheme=coupled primal" --set "discretisation=finite difference"
  ${_dir}/../../prm/catalyst_particle.prm)
dlmfd_cli_error_test(fluid_gradient_needs_primal "solid conduction|fluid gradient needs solid temperature scheme = coupled primal"
  --set "particles/solid conduction=fluid gradient" ${_dir}/../../prm/catalyst_particle.prm)
dlmfd_cli_error_test(simple_scheme_unstable "simple is unstable|rho_r c_pr - 1 = 0.8|use the coupled scheme"
  --set "particles/density ratio=1.8" --set "physics/Froude number=0.7957747155" --set "particles/solid multiplier quadrature=trapezoidal"
  --set "particles/solid temperature scheme=simple" --set "output/output directory=${CMAKE_CURRENT_BINARY_DIR}/simple_unstable"
  ${_dir}/../../prm/catalyst_particle.prm)
# ... and where its conduction part is: the Gauss rule at h = a/16 with dt = 0.005 (stable at 0.0025),
# on 1 and 2 ranks (lambda_T is the same on every rank, so is the decision)
set(_oscillating_simple_scheme
  --set "geometry/length=4" --set "geometry/height=4" --set "particles/particles=2, 2, 0.5" --set "particles/motion=fixed"
  --set "geometry/cells per unit length=32" --set "particles/solid temperature scheme=simple" --set "time/time step=0.005"
  --set "time/end time=0.5" ${_dir}/../../prm/catalyst_particle.prm)
set(_oscillation_message "simple is unstable|has oscillated from step to step|reduce the time step")
dlmfd_cli_error_test(simple_scheme_oscillates "${_oscillation_message}" ${_oscillating_simple_scheme}
  --set "output/output directory=${CMAKE_CURRENT_BINARY_DIR}/simple_oscillates")
add_test(NAME cli.simple_scheme_oscillates_2_ranks
  COMMAND bash ${_expect} ${DEAL_II_MPIEXEC} "${_oscillation_message}" -- -q -np 2 $<TARGET_FILE:dlmfd>
    ${_oscillating_simple_scheme} --set "output/output directory=${CMAKE_CURRENT_BINARY_DIR}/simple_oscillates_2_ranks")
set_tests_properties(cli.simple_scheme_oscillates_2_ranks PROPERTIES PROCESSORS 2)
# a solid-temperature run writes the solid meshes' series
add_test(NAME cli.solid_output
  COMMAND bash -c "rm -rf out_solid && $<TARGET_FILE:dlmfd> --set 'geometry/cells per unit length=8' --set 'time/end time=0.04' --set 'time/output interval=2' --set 'output/write vtu=true' --set 'output/output directory=out_solid' ${_dir}/../../prm/catalyst_particle.prm > /dev/null && for f in particle_solids.pvd particle_solids_000004.vtu particles.csv statistics.csv; do test -s out_solid/$f || { echo missing out_solid/$f; exit 1; }; done && grep -q heat_content out_solid/statistics.csv"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# the finite-difference path: serial only, and its temperature step is Crank-Nicolson ADI
add_test(NAME cli.fd_needs_one_rank
  COMMAND bash ${_expect} ${DEAL_II_MPIEXEC} "entry <discretisation>|one MPI rank|not on 2" -- -q -np 2 $<TARGET_FILE:dlmfd>
    --set "discretisation=finite difference" --set "output/output directory=${CMAKE_CURRENT_BINARY_DIR}/fd_two_ranks"
    ${_dir}/../../prm/heated_cavity_ra1e3.prm)
set_tests_properties(cli.fd_needs_one_rank PROPERTIES PROCESSORS 2)
dlmfd_cli_error_test(fd_temperature_theta "heated_cavity_ra1e3.prm|finite element/temperature theta|ADI Crank-Nicolson|0.5"
  --set "discretisation=finite difference" --set "finite element/temperature theta=1" ${_dir}/../../prm/heated_cavity_ra1e3.prm)

# checkpoint and resume (restart.sh, compare_runs.py): 2n steps against n steps + --resume + n steps,
# every column but the wall time bit-identical, and the final checkpoints' state and field data byte for byte
set(_restart ${_dir}/restart.sh $<TARGET_FILE:dlmfd> ${DEAL_II_MPIEXEC})
set(_cavity_prm ${_dir}/../../prm/heated_cavity_ra1e5.prm)
set(_cavity --set "geometry/cells per unit length=32" --set "time/output interval=50")
set(_settling_prm ${_dir}/../../prm/settling_stokes.prm)
set(_settling --set "geometry/cells per unit length=8" --set "time/output interval=5")
set(_catalyst_prm ${_dir}/../../prm/catalyst_particle.prm)
set(_catalyst ${_settling})
# a sheared periodic suspension of 10 particles whose collision forces act
set(_suspension_prm ${_dir}/sheared_suspension_short.prm)
set(_suspension)
# 4 Brownian particles (prm/nanofluid.prm shrunk as tests/particles/brownian_short): the resumed
# run must draw the same random forces (keyed on the step, no generator state in the checkpoint)
set(_nanofluid_prm ${_dir}/../../prm/nanofluid.prm)
set(_nanofluid --set "geometry/length=8" --set "geometry/height=8" --set "geometry/cells per unit length=8"
  --set "particles/random suspension/number of particles=4" --set "boundary conditions/top/wall temperature=8"
  --set "time/time step=0.001" --set "time/output interval=10")
# soft contact: a cylinder thrown obliquely at the wall (prm/wall_collision.prm at h = a/4, St about 500), resumed
# in the middle of its frictional contact (t = 0.59 to 0.645): the tangential spring and the contact force the
# next fluid step carries are in the checkpoint
set(_wall_collision_prm ${_dir}/../../prm/wall_collision.prm)
set(_wall_collision --set "geometry/cells per unit length=8" --set "particles/particles=2, 1.0, 0.5, 0.3, -1"
  --set "particles/density ratio=20" --set "physics/Reynolds number=500")
# soft contact in 3D: a sphere thrown obliquely at the wall (prm/sphere_wall_collision.prm at h = a/4), resumed
# in its frictional contact (t = 0.56 to 0.61): the tangential spring (a vector in the wall's plane) is in the
# checkpoint
set(_sphere_wall_collision_prm ${_dir}/../../prm/sphere_wall_collision.prm)
set(_sphere_wall_collision --set "geometry/cells per unit length=8" --set "particles/particles=1.5, 1.0, 1.5, 0.5, 0.3, -1, 0.2"
  --set "particles/density ratio=20" --set "physics/Reynolds number=500" --set "particles/collisions/friction coefficient=0.3")
set(_tight_solvers --set "linear solvers/velocity tolerance=1e-13" --set "linear solvers/pressure tolerance=1e-12"
  --set "linear solvers/temperature tolerance=1e-13")
macro(dlmfd_restart_test name np case t_half t_end)
  add_test(NAME cli.restart_${name} COMMAND bash ${_restart} ${_${case}_prm} ${CMAKE_CURRENT_BINARY_DIR}/restart_${name}
    ${np} ${np} ${np} ${t_half} ${t_end} exact ${_${case}} ${ARGN})
  set_tests_properties(cli.restart_${name} PROPERTIES PROCESSORS ${np})
endmacro()
dlmfd_restart_test(cavity 1 cavity 0.01 0.02 --set "output/write vtu=true")
dlmfd_restart_test(cavity_2_ranks 2 cavity 0.01 0.02 --set "output/write vtu=false")
dlmfd_restart_test(settling 1 settling 0.2 0.4 --set "output/write vtu=true")
dlmfd_restart_test(settling_2_ranks 2 settling 0.2 0.4)
dlmfd_restart_test(catalyst_coupled 1 catalyst 0.1 0.2)
dlmfd_restart_test(catalyst_coupled_2_ranks 2 catalyst 0.1 0.2)
# the coupled primal scheme with the conduction on the fluid's gradient at (2, 0.2, 1): the
# gradient the moving solid carries from one step to the next is in the checkpoint
set(_catalyst_fluid_gradient --set "particles/solid temperature scheme=coupled primal"
  --set "particles/solid conduction=fluid gradient" --set "particles/density ratio=2"
  --set "particles/conductivity ratio=0.2" --set "physics/Froude number=0.636619772368")
dlmfd_restart_test(catalyst_fluid_gradient 1 catalyst 0.1 0.2 ${_catalyst_fluid_gradient})
dlmfd_restart_test(catalyst_fluid_gradient_2_ranks 2 catalyst 0.1 0.2 ${_catalyst_fluid_gradient})
dlmfd_restart_test(fd_cavity 1 cavity 0.01 0.02 --set "discretisation=finite difference" --set "output/write vtu=false")
dlmfd_restart_test(suspension 1 suspension 0.1 0.2)
dlmfd_restart_test(suspension_2_ranks 2 suspension 0.1 0.2)
dlmfd_restart_test(soft_contact 1 wall_collision 0.61 0.7)
dlmfd_restart_test(soft_contact_2_ranks 2 wall_collision 0.61 0.7)
dlmfd_restart_test(sphere_soft_contact 1 sphere_wall_collision 0.585 0.65)
dlmfd_restart_test(sphere_soft_contact_2_ranks 2 sphere_wall_collision 0.585 0.65)
dlmfd_restart_test(brownian 1 nanofluid 0.05 0.1)
dlmfd_restart_test(brownian_2_ranks 2 nanofluid 0.05 0.1)
# written on 1 rank, resumed on 2: the mesh is repartitioned on loading. Against the
# uninterrupted 1-rank run the difference is the 2-rank round-off of the solvers, not
# the restart; in the suspension its smallest particle forces carry most of it
# (doc/verification.md, section 12)
add_test(NAME cli.restart_cavity_1_to_2_ranks COMMAND bash ${_restart} ${_cavity_prm}
  ${CMAKE_CURRENT_BINARY_DIR}/restart_1_to_2 1 1 2 0.01 0.02 1e-12 ${_cavity} ${_tight_solvers} --set "output/write vtu=false")
add_test(NAME cli.restart_suspension_1_to_2_ranks COMMAND bash ${_restart} ${_suspension_prm}
  ${CMAKE_CURRENT_BINARY_DIR}/restart_suspension_1_to_2 1 1 2 0.1 0.2 1e-7 ${_tight_solvers})
set_tests_properties(cli.restart_cavity_1_to_2_ranks cli.restart_suspension_1_to_2_ranks PROPERTIES PROCESSORS 2)

# a stop signal during the run: a checkpoint, exit 0, and the resumed run matches an uninterrupted one
add_test(NAME cli.stop_sigterm COMMAND bash ${_dir}/stop_signal.sh $<TARGET_FILE:dlmfd> ${DEAL_II_MPIEXEC} 1 TERM
  ${_cavity_prm} ${CMAKE_CURRENT_BINARY_DIR}/stop_sigterm 0.08 ${_cavity} --set "output/write vtu=false")
add_test(NAME cli.stop_sigusr1_2_ranks COMMAND bash ${_dir}/stop_signal.sh $<TARGET_FILE:dlmfd> ${DEAL_II_MPIEXEC} 2 USR1
  ${_suspension_prm} ${CMAKE_CURRENT_BINARY_DIR}/stop_sigusr1 0.3 --set "time/time step=0.001" --set "time/output interval=50")
set_tests_properties(cli.stop_sigusr1_2_ranks PROPERTIES PROCESSORS 2)

# checkpoints --resume cannot use: missing, changed parameters, truncated (the older one is then used)
add_test(NAME cli.bad_checkpoints COMMAND bash ${_dir}/bad_checkpoints.sh $<TARGET_FILE:dlmfd>
  ${_cavity_prm} ${CMAKE_CURRENT_BINARY_DIR}/bad_checkpoints ${_cavity} --set "output/write vtu=false")
# an output directory that cannot be created
dlmfd_cli_error_test(unwritable_output_directory "output directory|/proc/dlmfd_output" --set "output/output directory=/proc/dlmfd_output"
  ${_dir}/../../prm/heated_cavity_ra1e3.prm)
# every entry of --print-parameters: a wrong type, out of range and empty (one line naming it, exit 1),
# and the limits of its range (a run that finishes or ends with one line; no crash, hang or NaN)
add_test(NAME cli.parameter_sweep COMMAND python3 ${_dir}/parameter_sweep.py $<TARGET_FILE:dlmfd> ${_dir}/sweep_base.prm
  ${CMAKE_CURRENT_BINARY_DIR}/parameter_sweep)
set_tests_properties(cli.parameter_sweep PROPERTIES PROCESSORS 2)
# the isotherm pictures (doc/plot_isotherms.py reads the VTU without VTK): the plain sheared
# Couette cell (no particle) keeps T = y and u = y - 8 exactly; the reader must give them back;
# a close-up, one whose window holds no isotherm (colours only), and a bad window
add_test(NAME cli.isotherm_picture
  COMMAND bash -c "rm -rf iso && $<TARGET_FILE:dlmfd> --set 'particles/particles=' --set 'geometry/cells per unit length=4' --set 'time/time step=0.01' --set 'time/end time=0.02' --set 'time/output interval=1' --set 'output/write vtu=true' --set 'output/verbose=false' --set 'output/output directory=iso' ${_dir}/../../prm/sheared_particle.prm && /usr/bin/python3 ${_dir}/../../doc/plot_isotherms.py iso --compare y && /usr/bin/python3 ${_dir}/../../doc/plot_isotherms.py iso --field velocity:0 --compare 'y - 8' && /usr/bin/python3 ${_dir}/../../doc/plot_isotherms.py iso --out iso/isotherms.png && test -s iso/isotherms.png && /usr/bin/python3 ${_dir}/../../doc/plot_isotherms.py iso --increment 0.163 --window 5,11,5,11 --out iso/close_up.png && test -s iso/close_up.png && /usr/bin/python3 ${_dir}/../../doc/plot_isotherms.py iso --increment 10 --window 5,6,5,6 --out iso/no_isotherm.png && test -s iso/no_isotherm.png && ! /usr/bin/python3 ${_dir}/../../doc/plot_isotherms.py iso --window 11,5,5,11 --out iso/bad.png"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# a plate system without particles reports k_e (83) and k_e_bulk too (the reference a suspension's
# are read against): the plain sheared Couette cell keeps T = y, so both are 1 (the FE represents it exactly)
add_test(NAME cli.plate_statistics_without_particles
  COMMAND bash -c "rm -rf plate_alone && $<TARGET_FILE:dlmfd> --set 'particles/particles=' --set 'geometry/cells per unit length=4' --set 'time/time step=0.01' --set 'time/end time=0.03' --set 'time/output interval=1' --set 'time/steady state tolerance=0' --set 'output/verbose=false' --set 'output/output directory=plate_alone' ${_dir}/../../prm/sheared_particle.prm && /usr/bin/python3 -c \"import csv; rows = list(csv.DictReader(open('plate_alone/statistics.csv'))); assert len(rows) == 3 and all(abs(float(r[k]) - 1) < 1e-9 for r in rows for k in ('k_e', 'k_e_bulk')), rows\""
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# vtu interval: the fields at every third output step and at the last, the tables at every output step
add_test(NAME cli.vtu_interval
  COMMAND bash -c "rm -rf vtu_interval && $<TARGET_FILE:dlmfd> --set 'particles/particles=' --set 'geometry/cells per unit length=4' --set 'time/time step=0.01' --set 'time/end time=0.1' --set 'time/output interval=2' --set 'output/write vtu=true' --set 'output/vtu interval=3' --set 'time/steady state tolerance=0' --set 'output/verbose=false' --set 'output/output directory=vtu_interval' ${_dir}/../../prm/sheared_particle.prm && test \"$(cd vtu_interval && ls fluid_*.pvtu | tr '\\n' ' ')\" = 'fluid_000000.pvtu fluid_000006.pvtu fluid_000010.pvtu ' && test $(grep -c '<DataSet' vtu_interval/fluid.pvd) = 3 && test $(tail -n +2 vtu_interval/statistics.csv | wc -l) = 5"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# the one-time Courant warning (above 0.5): dt = 0.01 at h = a/8 in the sheared cell (1.28 at the plates), and none at its dt (0.32)
add_test(NAME cli.courant_warning
  COMMAND bash -c "$<TARGET_FILE:dlmfd> --set 'particles/particles=' --set 'time/time step=0.01' --set 'time/end time=0.03' --set 'output/write vtu=false' --set 'output/verbose=false' --set 'output/output directory=courant' ${_dir}/../../prm/sheared_particle.prm > courant.out && test $(grep -c 'Courant number max|u| dt / h = 1.28 > 0.5' courant.out) = 1 && $<TARGET_FILE:dlmfd> --set 'particles/particles=' --set 'time/end time=0.0075' --set 'output/write vtu=false' --set 'output/verbose=false' --set 'output/output directory=courant' ${_dir}/../../prm/sheared_particle.prm > courant.out && ! grep -q Courant courant.out"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# fluctuating hydrodynamics on the FD path, the whole step in the plate cell: its mean kinetic energy
# against the FE path's in trapezoidal + lumped mode (the same operators), within 2 % (measured 0.6 %)
add_test(NAME cli.fluctuating_finite_difference
  COMMAND bash -c "rm -rf fluctuating_fd fluctuating_fe && $<TARGET_FILE:dlmfd> --set 'discretisation=finite difference' --set 'geometry/periodic in y=false' --set 'time/end time=3' --set 'output/verbose=false' --set 'output/output directory=fluctuating_fd' ${_dir}/../../prm/fluctuating_fluid.prm && $<TARGET_FILE:dlmfd> --set 'finite element/quadrature=trapezoidal' --set 'finite element/mass matrix=lumped' --set 'geometry/periodic in y=false' --set 'time/end time=3' --set 'output/verbose=false' --set 'output/output directory=fluctuating_fe' ${_dir}/../../prm/fluctuating_fluid.prm && /usr/bin/python3 ${_dir}/fluctuating_fd_check.py fluctuating_fd/statistics.csv fluctuating_fe/statistics.csv 0.5 0.02"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# the running means of k_d, k_e and the plate gradient that the sheared-suspension plots read
add_test(NAME cli.running_means COMMAND /usr/bin/python3 ${_dir}/running_means_check.py ${_dir}/../../doc/running_means.py
  ${CMAKE_CURRENT_BINARY_DIR}/running_means)
