//! The smoke test an unpacked `.fmu` carries (FMI-LS-REF's `experiment/smoke-test`, our
//! experiment format: `docs/reference/experiments.md`), run by this importer: on the host, and
//! under Wine and qemu by `fmu-platform`, so that the evidence is checked where the binaries
//! run. Co-Simulation, as `mobman verify` runs it through fmpy: the nominal parameter set applied
//! in initialization mode, the inputs interpolated linearly and set at each communication point
//! before the step, the outputs read after it, every output compared with the shipped result at
//! its times.

use crate::master::Importer;
use std::path::Path;

/// The layered standard's folder in an unpacked `.fmu`.
pub const FOLDER: &str = "extra/org.fmi-standard.fmi-ls-ref";

/// A CSV of signals: the header's names and the rows.
pub struct Table {
    pub names: Vec<String>,
    pub rows: Vec<Vec<f64>>,
}

impl Table {
    /// Reads `path`: a header, then rows of numbers, the first column time.
    pub fn read(path: &Path) -> Result<Table, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let mut lines = text.lines().filter(|l| !l.trim().is_empty());
        let names: Vec<String> = lines
            .next()
            .ok_or_else(|| format!("{}: empty", path.display()))?
            .split(',')
            .map(|s| s.trim().to_string())
            .collect();
        let rows = lines
            .map(|l| {
                l.split(',')
                    .map(|x| x.trim().parse::<f64>())
                    .collect::<Result<Vec<f64>, _>>()
                    .map_err(|e| format!("{}: {e}", path.display()))
            })
            .collect::<Result<Vec<_>, _>>()?;
        if names.first().map(String::as_str) != Some("time")
            || rows.iter().any(|r| r.len() != names.len())
        {
            return Err(format!(
                "{}: not a table of time and signals",
                path.display()
            ));
        }
        Ok(Table { names, rows })
    }

    /// Column `k` at `t`: linear between rows, held outside them.
    fn at(&self, k: usize, t: f64) -> f64 {
        let i = self.rows.partition_point(|r| r[0] <= t);
        match (i, self.rows.get(i)) {
            (0, _) => self.rows[0][k],
            (_, None) => self.rows[i - 1][k],
            (_, Some(next)) => {
                let prev = &self.rows[i - 1];
                let w = (t - prev[0]) / (next[0] - prev[0]);
                prev[k] + w * (next[k] - prev[k])
            }
        }
    }
}

/// The Real values of an SSP 1.0 parameter set, by name (an Integer is returned as a Real: the
/// test FMUs' only one, the trajectory's `platform`, is compared with its start, not set).
pub fn read_ssv(path: &Path) -> Result<Vec<(String, f64, bool)>, String> {
    use quick_xml::events::Event;
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut reader = quick_xml::Reader::from_str(&text);
    let (mut out, mut name) = (Vec::new(), None);
    loop {
        match reader.read_event() {
            Ok(Event::Start(e) | Event::Empty(e)) => match e.local_name().as_ref() {
                b"Parameter" => name = crate::attr(&e, "name"),
                kind @ (b"Real" | b"Integer") => {
                    let value = crate::attr(&e, "value").and_then(|v| v.parse().ok());
                    if let (Some(n), Some(v)) = (name.take(), value) {
                        out.push((n, v, kind == b"Real"));
                    }
                }
                _ => {}
            },
            Ok(Event::Eof) => return Ok(out),
            Err(e) => return Err(format!("{}: {e}", path.display())),
            _ => {}
        }
    }
}

/// The worst point of a smoke test.
#[derive(Debug)]
pub struct Verdict {
    /// The largest deviation over what the tolerance allows there (`<= 1` passes).
    pub ratio: f64,
    pub signal: String,
    pub time: f64,
}

fn number(doc: &serde_json::Value, key: &str) -> Result<f64, String> {
    doc[key]
        .as_f64()
        .ok_or_else(|| format!("smoke-test.json: {key} is not a number"))
}

/// Runs the smoke test of the unpacked FMU `root` through `fmu` (loaded from the same folder).
pub fn smoke_test<F: Importer>(fmu: &F, root: &Path) -> Result<Verdict, String> {
    let folder = root.join(FOLDER);
    let file = folder.join("smoke-test.json");
    let doc: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(&file).map_err(|e| format!("{}: {e}", file.display()))?,
    )
    .map_err(|e| format!("{}: {e}", file.display()))?;
    if doc["format"] != "mobman-experiment" || doc["interfaceType"] != "CoSimulation" {
        return Err(format!(
            "{}: not a Co-Simulation experiment",
            file.display()
        ));
    }
    let (start, stop, h) = (
        number(&doc, "startTime")?,
        number(&doc, "stopTime")?,
        number(&doc, "stepSize")?,
    );
    let (relative, absolute) = (
        number(&doc["tolerance"], "relative")?,
        number(&doc["tolerance"], "absolute").unwrap_or(0.0),
    );
    let mut reals = Vec::new();
    for set in doc["parameters"].as_array().into_iter().flatten() {
        for (name, value, real) in read_ssv(&folder.join(set.as_str().unwrap_or_default()))? {
            if real {
                reals.push((name, value));
            }
        }
    }
    let named: Vec<(&str, f64)> = reals.iter().map(|(n, v)| (n.as_str(), *v)).collect();
    let instance = fmu.initialized_with("smoke test", &named);
    let inputs = match doc["inputs"].as_str() {
        Some(name) => Some(Table::read(&folder.join(name))?),
        None => None,
    };
    let input_vrs: Vec<u32> = inputs
        .iter()
        .flat_map(|t| t.names[1..].iter().map(|n| fmu.vr(n)))
        .collect();
    let reference = Table::read(&folder.join(doc["result"].as_str().unwrap_or_default()))?;
    let output_vrs: Vec<u32> = reference.names[1..].iter().map(|n| fmu.vr(n)).collect();
    // As fmpy: the inputs of t_n set before the step from t_n, the outputs read after it (at
    // t_n+1, computed with the inputs held over the step), and at the start.
    let set_inputs = |t: f64| -> Result<(), String> {
        if let Some(table) = &inputs {
            let values: Vec<f64> = (1..table.names.len()).map(|k| table.at(k, t)).collect();
            if !F::set(&instance, &input_vrs, &values) {
                return Err(format!("setting the inputs at t = {t} failed"));
            }
        }
        Ok(())
    };
    let read_outputs = |t: f64| -> Result<Vec<f64>, String> {
        let mut row = vec![0.0; output_vrs.len()];
        if !F::get(&instance, &output_vrs, &mut row) {
            return Err(format!("reading the outputs at t = {t} failed"));
        }
        row.insert(0, t);
        Ok(row)
    };
    let steps = ((stop - start) / h).round() as usize;
    set_inputs(start)?;
    let mut simulated = vec![read_outputs(start)?];
    for n in 0..steps {
        let t = start + n as f64 * h;
        set_inputs(t)?;
        F::step(&instance, t, h)?;
        simulated.push(read_outputs(start + (n + 1) as f64 * h)?);
    }
    compare(&simulated, &reference, h, relative, absolute)
}

/// `simulated` (one row per communication point, step `h`) against `reference` at its times.
fn compare(
    simulated: &[Vec<f64>],
    reference: &Table,
    h: f64,
    relative: f64,
    absolute: f64,
) -> Result<Verdict, String> {
    let mut worst = Verdict {
        ratio: 0.0,
        signal: String::new(),
        time: 0.0,
    };
    for k in 1..reference.names.len() {
        let scale = reference
            .rows
            .iter()
            .map(|r| r[k].abs())
            .fold(0.0, f64::max);
        for r in &reference.rows {
            let row = simulated
                .get((r[0] / h).round() as usize)
                .filter(|s| (s[0] - r[0]).abs() <= 1e-9)
                .ok_or_else(|| format!("no communication point at t = {}", r[0]))?;
            let allowed = absolute + relative * (r[k].abs() + scale);
            let deviation = (row[k] - r[k]).abs();
            let ratio = if deviation == 0.0 {
                0.0
            } else {
                deviation / allowed
            };
            if ratio > worst.ratio || ratio.is_nan() {
                worst = Verdict {
                    ratio: if ratio.is_nan() { f64::INFINITY } else { ratio },
                    signal: reference.names[k].clone(),
                    time: r[0],
                };
            }
        }
    }
    Ok(worst)
}
