//! The `cablerank` binary: everything lives in [`cablerank_cli::run`].

fn main() {
    std::process::exit(cablerank_cli::run(std::env::args_os()));
}
