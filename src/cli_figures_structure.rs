//! `gyrobeam figures` for a structure model (`--config STRUCTURE_FILE` or `--example
//! NAME`): the structure family of `gyrobeam-figures`, written like the thesis set.

use std::path::Path;
use std::time::Instant;

use gyrobeam_figures::structure::{self as sf, StructureFigureData};
use gyrobeam_plot::{render, Format, PlotError};
use gyrobeam_structure::StructureModel;

use super::{parse_list, FiguresArgs};
use crate::Failure;

/// The structure model of `--example` or of a structure `--config` file, with its name for
/// the titles; `None` for the thesis set.
pub(super) fn source(args: &FiguresArgs) -> Result<Option<(StructureModel, String)>, Failure> {
    if let Some(name) = &args.example {
        let text = crate::cli_structure::example(name)?;
        let model = StructureModel::from_json_str(&text)
            .map_err(|e| Failure(format!("--example {name}: {e}")))?;
        return Ok(Some((model, name.clone())));
    }
    let Some(model) = crate::cli_structure::structure_config(&args.config)? else {
        return Ok(None);
    };
    let label = args
        .config
        .as_deref()
        .and_then(|p| Path::new(p).file_stem())
        .map_or("the structure".to_string(), |s| {
            s.to_string_lossy().into_owned()
        });
    Ok(Some((model, label)))
}

/// Writes the structure figures.
pub(super) fn run(
    args: &FiguresArgs,
    (model, label): (StructureModel, String),
) -> Result<(), Failure> {
    if args.index {
        print!("{}", sf::structure_index_markdown());
        return Ok(());
    }
    let start = Instant::now();
    let formats = parse_list("--format", &args.format, Format::parse)?;
    let names: Vec<&str> = match &args.only {
        None => sf::structure_names(),
        Some(list) => parse_list("--only", list, |n| sf::structure_entry(n).map(|e| e.name))?,
    };
    if model.rotors().is_empty() && model.cmgs().is_empty() {
        return Err(Failure(
            "--config: the structure has no rotor or CMG: nothing to draw against spin".into(),
        ));
    }
    let mut data = StructureFigureData::new(&model, &label);
    if let Some(spec) = &args.spin {
        let v = spec.values();
        if v.len() < 2 {
            return Err(Failure(
                "--spin: the Campbell diagram needs START:STOP:COUNT with COUNT >= 2".into(),
            ));
        }
        data = data.spins(v);
    }
    if let Some(w) = args.shape_spin {
        data = data.shape_spin(w);
    }
    if let Some(r) = &args.rotor {
        data = data.rotor(r);
    }
    if args.out.trim().is_empty() {
        return Err(Failure("--out: the directory path is empty".into()));
    }
    let mut built = Vec::with_capacity(names.len());
    for n in &names {
        built.push(sf::build_structure(n, &mut data)?);
    }
    // The whole set or nothing, as for the thesis figures.
    let staging = crate::cli_io::Staging::new("--out", Path::new(&args.out))?;
    let dir = staging.dir();
    let out_err = |e: PlotError| match e {
        PlotError::Io { path, message } => Failure(format!("--out {path}: {message}")),
        other => Failure(other.to_string()),
    };
    let write = |b: &gyrobeam_figures::BuiltFigure| {
        let mut written = render::write_figure(&b.figure, dir, &formats).map_err(out_err)?;
        if args.data {
            let path = dir.join(format!("{}.csv", b.figure.name));
            std::fs::write(&path, b.table.to_csv())
                .map_err(|e| Failure(format!("--out {}: {e}", path.display())))?;
            written.push(path);
        }
        Ok::<_, Failure>(written)
    };
    // Rasterising is most of the time: one thread per figure.
    let results: Vec<Result<Vec<std::path::PathBuf>, Failure>> = std::thread::scope(|scope| {
        let handles: Vec<_> = built.iter().map(|b| scope.spawn(|| write(b))).collect();
        handles
            .into_iter()
            .map(|h| {
                h.join()
                    .unwrap_or_else(|_| Err(Failure("a figure writer panicked".into())))
            })
            .collect()
    });
    let results = results.into_iter().collect::<Result<Vec<_>, Failure>>()?;
    let landed: Vec<Vec<String>> = results
        .iter()
        .map(|w| {
            w.iter()
                .map(|p| staging.landed(p).display().to_string())
                .collect()
        })
        .collect();
    staging.commit()?;
    crate::cli_structure::say_read(&model);
    let mut files = 0;
    for (n, shown) in names.iter().zip(landed) {
        println!("{n}: {}", shown.join(" "));
        files += shown.len();
    }
    println!(
        "{} structure figures of {label}, {files} files in {:.2} s",
        names.len(),
        start.elapsed().as_secs_f64()
    );
    Ok(())
}
