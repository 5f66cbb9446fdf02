//! Writes `modelDescription/mobman_trajectory.xml` and `dist/mobman_trajectory.fmu` (see `mobman_packager::main`).

fn main() {
    mobman_packager::main::<mobman_trajectory::Trajectory>(
        mobman_trajectory::README,
        "libmobman_trajectory.so",
    );
}
