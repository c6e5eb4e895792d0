//! Paper Example 3: synthesize the tree and print a run against an adversarial
//! environment.

fn main() -> std::process::ExitCode {
    match bt_examples::show_run("paper-example-3", 120) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::ExitCode::FAILURE
        }
    }
}
