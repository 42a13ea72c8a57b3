//! The `wetdem` command: parse the command line, run the deck, map the outcome to an exit
//! status (0 success, 1 deck error, 2 command-line error, 128 + the signal's number for a run
//! stopped by SIGINT or SIGTERM).

fn main() {
    std::process::exit(wetdem::cli::main(std::env::args_os().collect()));
}
