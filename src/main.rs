//! The `mario-pca` binary: everything lives in the library.

fn main() -> std::process::ExitCode {
    mario_pca::cli::run()
}
