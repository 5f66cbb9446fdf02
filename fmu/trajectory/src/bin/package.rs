//! `package-mobman_trajectory fmu` zips `dist/mobman_trajectory.fmu`; `package-mobman_trajectory xml` writes `modelDescription/mobman_trajectory.xml` (see `mobman_packager::main`).

mobman_packager::package_main! { mobman_trajectory::Trajectory, mobman_trajectory::README,
include_str!("../../mobman_trajectory_ref.csv"), DIFF_DRIVE }
