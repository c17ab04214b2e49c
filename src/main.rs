use clap::Parser;

fn main() {
    let cli = gaitsim::cli::Cli::parse();
    if let Err(e) = gaitsim::cli::run(cli) {
        eprintln!("error: {e}");
        // a case stopped by a scheduler's signal is not a failure: its batch script requeues it
        let interrupted = e.downcast_ref::<gaitsim::sweep::Interrupted>().is_some();
        std::process::exit(if interrupted { gaitsim::sweep::Interrupted::EXIT_CODE } else { 1 });
    }
}
