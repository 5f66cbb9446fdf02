//! `package-mobman_trajectory fmu` zips `dist/mobman_trajectory.fmu`; `package-mobman_trajectory xml` writes `modelDescription/mobman_trajectory.xml` (see `mobman_packager::main`).

fn main() {
    mobman_packager::main::<mobman_trajectory::Trajectory>(
        mobman_trajectory::README,
        "libmobman_trajectory.so",
    );
}
