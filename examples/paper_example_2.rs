//! Paper Example 2: synthesize the tree and print a run against an adversarial
//! environment.

fn main() -> std::process::ExitCode {
    match bt_examples::show_run("paper-example-2", 300) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::ExitCode::FAILURE
        }
    }
}
