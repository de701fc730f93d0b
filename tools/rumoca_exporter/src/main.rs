//! Exports one Modelica model of modelica/AFTC as a source FMU with rumoca.
//!
//! Usage: aftc-rumoca-export MODEL FILE TARGET OUTDIR [SOURCE_ROOT...]
//! TARGET is `fmi2` or `fmi3`; OUTDIR receives modelDescription.xml and sources/.
//! Built by tools/build_exporter.sh; run by `make export`.

use std::path::PathBuf;
use std::process::ExitCode;

struct Request {
    model: String,
    file: String,
    target: String,
    out_dir: PathBuf,
    source_roots: Vec<String>,
}

fn parse_args(args: &[String]) -> Result<Request, String> {
    if args.len() < 5 {
        return Err("usage: aftc-rumoca-export MODEL FILE fmi2|fmi3 OUTDIR [SOURCE_ROOT...]".into());
    }
    let target = args[3].clone();
    if target != "fmi2" && target != "fmi3" {
        return Err(format!("target `{target}`: expected fmi2 or fmi3"));
    }
    Ok(Request {
        model: args[1].clone(),
        file: args[2].clone(),
        target,
        out_dir: PathBuf::from(&args[4]),
        source_roots: args[5..].to_vec(),
    })
}

fn export(request: &Request) -> Result<(), String> {
    let result = rumoca::Compiler::new()
        .model(&request.model)
        .source_roots(&request.source_roots)
        .compile_file(&request.file)
        .map_err(|error| format!("{}: {}: {error}", request.file, request.model))?;
    rumoca::compile_packaged_target(&result, &request.model, &request.target, request.out_dir.clone())
        .map_err(|error| format!("{}: {} ({}): {error:#}", request.file, request.model, request.target))
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().collect();
    match parse_args(&args).and_then(|request| export(&request)) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::FAILURE
        }
    }
}
