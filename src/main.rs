//! The `mario-pca` binary: everything lives in the library.

fn main() -> std::process::ExitCode {
    // Like other command-line tools, end quietly when the reader of our output goes away
    // (`mario-pca trace … | head`) instead of panicking on the failed write. Rust starts
    // programs with SIGPIPE ignored; restore the default.
    #[cfg(unix)]
    // SAFETY: called first thing in main, before any thread exists; SIG_DFL is a valid
    // disposition for SIGPIPE.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    mario_pca::cli::run()
}
