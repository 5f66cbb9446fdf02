//! `package-mobman_trajectory fmu` zips `dist/mobman_trajectory.fmu`; `package-mobman_trajectory xml` writes `modelDescription/mobman_trajectory.xml` (see `mobman_packager::main`).

fn main() {
    let docs = mobman_packager::Docs {
        readme: mobman_trajectory::README,
        reference_csv: include_str!("../../mobman_trajectory_ref.csv"),
        drawing: mobman_packager::DIFF_DRIVE,
    };
    mobman_packager::main::<mobman_trajectory::Trajectory>(&docs);
}
