//! The command line's one reader of model files given by `--config`: a structure file is
//! parsed with its `imported` paths relative to its own folder, and every file it reads
//! is recorded as an input of the run (an output may not overwrite one).

use gyrobeam_structure as st;

use crate::Failure;

/// `Some(model)` if `--config` names a structure file (said on stderr), `None` for a beam
/// model file or no file.
pub(crate) fn structure_config(
    config: &Option<String>,
) -> Result<Option<st::StructureModel>, Failure> {
    let Some(path) = config else { return Ok(None) };
    crate::cli_io::input(std::path::Path::new(path));
    // A file that cannot be read is named here for every command (the ones that take only
    // structure files would otherwise call it "not a structure model").
    let text = st::limits::read_text(std::path::Path::new(path))
        .map_err(|e| Failure(format!("--config {path}: {e}")))?;
    if st::detect_kind(&text).ok() != Some(st::ModelKind::Structure) {
        return Ok(None);
    }
    let dir = std::path::Path::new(path)
        .parent()
        .unwrap_or(std::path::Path::new("."));
    let model = st::StructureModel::from_json_str_in(&text, dir)
        .map_err(|e| Failure(format!("--config {path}: {e}")))?;
    if let Some(files) = &model.spec().imported {
        for f in [&files.mass_matrix, &files.stiffness_matrix, &files.dofs] {
            crate::cli_io::input(&dir.join(f));
        }
    }
    Ok(Some(model))
}
