use clap::Parser;

fn main() {
    if let Some(missing) = missing_cpu_features() {
        eprintln!("error: this gaitsim was built for x86-64-v3 (.cargo/config.toml), but this CPU lacks {missing}; \
                   rebuild it here with `RUSTFLAGS= cargo build --release`");
        std::process::exit(1);
    }
    let cli = gaitsim::cli::Cli::parse();
    if let Err(e) = gaitsim::cli::run(cli) {
        eprintln!("error: {e}");
        // a run stopped by a signal after its checkpoint is not a failure: a batch script
        // requeues the case, a user resumes the optimization
        let stopped = e.downcast_ref::<gaitsim::optim::stop::Stopped>().is_some();
        std::process::exit(if stopped { gaitsim::optim::stop::Stopped::EXIT_CODE } else { 1 });
    }
}

/// The x86-64-v3 features the build assumes and this CPU lacks, read from CPUID directly
/// (`is_x86_feature_detected!` answers true at compile time for features the build enables).
/// Checked first, so that such a CPU gets a message instead of SIGILL at the first AVX2
/// instruction.
#[cfg(all(target_arch = "x86_64", target_feature = "avx2"))]
fn missing_cpu_features() -> Option<String> {
    use std::arch::x86_64::{__cpuid, __cpuid_count};
    #[allow(unused_unsafe)]
    let (l1, l7, ext) = unsafe { (__cpuid(1), __cpuid_count(7, 0), __cpuid(0x8000_0001)) };
    let need = [
        ("FMA", l1.ecx >> 12), ("MOVBE", l1.ecx >> 22), ("OSXSAVE", l1.ecx >> 27), ("AVX", l1.ecx >> 28),
        ("F16C", l1.ecx >> 29), ("BMI1", l7.ebx >> 3), ("AVX2", l7.ebx >> 5), ("BMI2", l7.ebx >> 8), ("LZCNT", ext.ecx >> 5),
    ];
    let missing: Vec<&str> = need.iter().filter(|(_, bit)| bit & 1 == 0).map(|(name, _)| *name).collect();
    (!missing.is_empty()).then(|| missing.join(", "))
}

#[cfg(not(all(target_arch = "x86_64", target_feature = "avx2")))]
fn missing_cpu_features() -> Option<String> {
    None
}
