//! `gaitsim geometry`: Muscle lengths and moment arms at given poses.

use crate::engine;
use crate::engine::State;
use crate::error::InputError;
use crate::io::read_numeric_csv;
use crate::io::write_atomic;
use std::path::PathBuf;
use super::CmdResult;
use super::check_overwrite;
use super::model_arg;


#[derive(clap::Args)]
// negative numbers parse as values, so `--duration -1` is refused by name
#[command(allow_negative_numbers = true)]
pub struct Args {
    #[arg(long)]
    pub(crate) model: Option<String>,
    /// CSV with one row per pose and a column per coordinate (rad, m).
    #[arg(long)]
    pub(crate) poses: String,
    #[arg(long)]
    pub(crate) out: PathBuf,
    #[arg(long)]
    pub(crate) force: bool,
}

pub(crate) fn run(a: Args) -> CmdResult {
    let Args { model, poses, out, force } = a;
    let model = model_arg(&model)?;
    check_overwrite(&out, force)?;
    let t = read_numeric_csv(&poses)?;
    let mut idx = Vec::new();
    for c in &t.columns {
        let i = model.coordinate_index(c).ok_or_else(|| InputError::new(&poses, Some(1), c.clone(),
            format!("`{c}` is not a coordinate of model {}", model.name)))?;
        idx.push(i);
    }
    let mut header: Vec<String> = t.columns.clone();
    for m in &model.muscles {
        header.push(format!("{}.length", m.name));
        for &j in &m.crossed {
            header.push(format!("{}.moment_arm.{}", m.name, model.coordinates[j].name));
        }
    }
    let mut st = State::new(&model);
    let text = crate::io::csv_rows::table(&header, |csv| {
        for r in &t.rows {
            st.q = model.default_q();
            for (k, &i) in idx.iter().enumerate() {
                st.q[i] = r[k];
            }
            engine::kinematics(&model, &mut st);
            engine::muscle_geometry(&model, &mut st);
            r.iter().try_for_each(|v| csv.number(*v))?;
            for (mi, m) in model.muscles.iter().enumerate() {
                csv.number(st.mtu_length[mi])?;
                for &j in &m.crossed {
                    csv.number(-st.dl_dq[mi][j])?;
                }
            }
            csv.end_row()?;
        }
        Ok(())
    })?;
    write_atomic(&out, text.as_bytes())?;
    eprintln!("wrote {} poses to {}", t.rows.len(), out.display());
    Ok(())
}
