fn main() -> std::process::ExitCode {
    ident::cli::main()
}
