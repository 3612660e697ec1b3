//! `gyrobeam figures`: parses the flags, asks `gyrobeam-figures` for each figure of its
//! catalogue, has `gyrobeam-plot` write the files, and prints what was written.

use std::path::Path;
use std::time::Instant;

use gyrobeam_figures::{catalogue, FigureData, FigureId};
use gyrobeam_plot::{render, Format, PlotError};

use super::{load_model, Failure};

fn only_help() -> String {
    format!(
        "Comma-separated figure names; every figure if absent. The figures:\n{}",
        catalogue::help_list()
    )
}

/// Arguments of `gyrobeam figures`.
#[derive(clap::Args, Debug)]
pub struct FiguresArgs {
    /// Directory to write into (created if absent).
    #[arg(long, default_value = "figures")]
    out: String,
    /// Comma-separated formats: svg, png.
    #[arg(long, default_value = "svg,png")]
    format: String,
    #[arg(long, help = "Comma-separated figure names (e.g. fig5_3,fig5_10,campbell); every figure if absent", long_help = only_help())]
    only: Option<String>,
    /// Model file (JSON); the thesis' model if absent.
    #[arg(long)]
    config: Option<String>,
    /// Also write the numbers behind each figure as NAME.csv beside it.
    #[arg(long)]
    data: bool,
    /// Print the figure index of figures/README.md (generated from the catalogue) and exit.
    #[arg(long)]
    index: bool,
}

fn parse_list<T, E: std::fmt::Display>(
    flag: &str,
    text: &str,
    parse: impl Fn(&str) -> Result<T, E>,
) -> Result<Vec<T>, Failure>
where
    T: PartialEq,
{
    let mut out = Vec::new();
    for item in text.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let v = parse(item).map_err(|e| Failure(format!("{flag}: {e}")))?;
        if !out.contains(&v) {
            out.push(v);
        }
    }
    if out.is_empty() {
        return Err(Failure(format!("{flag}: empty list")));
    }
    Ok(out)
}

/// Runs `gyrobeam figures`.
pub fn run(args: FiguresArgs) -> Result<(), Failure> {
    if args.index {
        print!("{}", gyrobeam_figures::index_markdown());
        return Ok(());
    }
    let start = Instant::now();
    let formats = parse_list("--format", &args.format, Format::parse)?;
    let figures = match &args.only {
        None => FigureId::all(),
        Some(list) => parse_list("--only", list, FigureId::parse)?,
    };
    let model = load_model(&args.config)?;
    if args.out.trim().is_empty() {
        return Err(Failure("--out: the directory path is empty".into()));
    }
    let dir = Path::new(&args.out);
    std::fs::create_dir_all(dir).map_err(|e| Failure(format!("--out {}: {e}", args.out)))?;
    let out_err = |e: PlotError| match e {
        PlotError::Io { path, message } => Failure(format!("--out {path}: {message}")),
        other => Failure(other.to_string()),
    };
    let mut files = 0;
    let mut data = FigureData::new(&model);
    for id in &figures {
        let built = gyrobeam_figures::build(*id, &mut data)?;
        let mut written = render::write_figure(&built.figure, dir, &formats).map_err(out_err)?;
        if args.data {
            let path = dir.join(format!("{}.csv", built.figure.name));
            std::fs::write(&path, built.table.to_csv())
                .map_err(|e| Failure(format!("--out {}: {e}", path.display())))?;
            written.push(path);
        }
        files += written.len();
        let names: Vec<String> = written.iter().map(|p| p.display().to_string()).collect();
        println!("{}: {}", id.name(), names.join(" "));
    }
    println!(
        "{} figures, {files} files in {:.2} s",
        figures.len(),
        start.elapsed().as_secs_f64()
    );
    Ok(())
}
