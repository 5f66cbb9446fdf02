//! Packaging of the FMUs in both editions: `modelDescription.xml` from each variable table (the
//! FMI 2.0 or 3.0 dialect), an HTML page of documentation, and the `.fmu` zip with the release
//! binaries (one library serves both editions; only the folder names differ).

pub mod evidence;

use mobman_fmi::{Causality, Model, Start, Variable};
use std::io::Write;
use std::path::{Path, PathBuf};

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn variable_row(v: &Variable) -> String {
    let start = match (v.causality, v.start) {
        (Causality::Output | Causality::Local, _) => String::new(),
        (_, Start::Real(x)) => x.to_string(),
        (_, Start::Integer(i)) => i.to_string(),
    };
    format!(
        "<tr><td><code>{}</code></td><td>{}</td><td>{:?}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
        escape(v.name),
        v.vr,
        v.causality,
        escape(v.unit),
        start,
        escape(v.description)
    )
}

/// The FMU's readme as HTML (CommonMark, by pulldown-cmark; raw HTML in it is escaped).
fn markdown(text: &str) -> String {
    use pulldown_cmark::{Event, Parser};
    let events = Parser::new(text).map(|e| match e {
        Event::Html(h) | Event::InlineHtml(h) => Event::Text(h),
        other => other,
    });
    let mut html = String::new();
    pulldown_cmark::html::push_html(&mut html, events);
    html
}

/// `documentation/index.html`: what the FMU computes (its readme, rendered) and the variable
/// table, self-contained (no file the `.fmu` does not carry).
pub fn documentation<M: Model>(readme: &str, platforms: &str, edition: Edition) -> String {
    let info = M::INFO;
    let rows: String = M::variables().iter().map(variable_row).collect();
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head><meta charset=\"utf-8\"><title>{id}</title>\n\
         <style>body{{font-family:sans-serif;max-width:60em;margin:2em auto}}td,th{{padding:2px 8px;text-align:left}}\
         tr:nth-child(even){{background:#f4f4f4}}pre{{white-space:pre-wrap}}</style></head>\n<body>\n\
         <h1>{id}</h1>\n<p>{name}. {descr}</p>\n<p>This file is the <strong>{edition}</strong> edition ({interfaces}); {token_name} <code>{guid}</code>; binaries for {platforms}.</p>\n\
         <h2>What it computes</h2>\n{readme}\n<h2>Frames and angles</h2>\n\
         <p><img src=\"frames.svg\" alt=\"the frames, angles and lengths of the mobile manipulator\" style=\"max-width:100%\"></p>\n\
         <h2>Variables</h2>\n\
         <table>\n<tr><th>name</th><th>vr</th><th>causality</th><th>unit</th><th>start</th><th>description</th></tr>\n{rows}</table>\n\
         </body>\n</html>\n",
        id = escape(info.model_identifier),
        name = escape(info.model_name),
        descr = escape(info.description),
        guid = edition.token::<M>(),
        edition = edition.name(),
        interfaces = if M::N_STATES > 0 { "Co-Simulation and Model Exchange" } else { "Co-Simulation" },
        token_name = if edition == Edition::Fmi2 { "GUID" } else { "instantiationToken" },
        readme = markdown(readme),
        platforms = escape(platforms),
    )
}

/// The drawing of the frames and angles (`documentation/frames.svg`) and the icon an FMU
/// carries, written by `make drawings` (`mobman.present.drawing`) and checked in.
#[derive(Debug, Clone, Copy)]
pub struct Drawing {
    pub frames_svg: &'static str,
    pub icon_png: &'static [u8],
}

/// The differential drive's drawing and icon.
pub const DIFF_DRIVE: Drawing = Drawing {
    frames_svg: include_str!("../../common/assets/frames.svg"),
    icon_png: include_bytes!("../../common/assets/model.png"),
};

/// The car-like platform's drawing (steering angle, wheelbase, look-ahead point) and icon.
pub const CAR_LIKE: Drawing = Drawing {
    frames_svg: include_str!("../../common/assets/car_frames.svg"),
    icon_png: include_bytes!("../../common/assets/car_model.png"),
};

/// The paper's relative errors of the differential drive's estimates (spec §2), by name.
pub fn diff_errors() -> Vec<(&'static str, f64)> {
    use mobman_model::params::PAPER_RELATIVE_ERRORS;
    mobman_model::Params::NAMES
        .into_iter()
        .zip(PAPER_RELATIVE_ERRORS)
        .collect()
}

/// The car-like platform's (spec §8).
pub fn car_errors() -> Vec<(&'static str, f64)> {
    use mobman_model::car_dynamics::CarParams;
    CarParams::NAMES
        .into_iter()
        .zip(CarParams::PAPER_RELATIVE_ERRORS)
        .collect()
}

/// The paper's relative errors of a platform's estimates, by parameter name.
pub type Errors = fn() -> Vec<(&'static str, f64)>;

/// What an FMU crate ships besides its library: its readme (the documentation page), the
/// reference result of its default experiment (`documentation/<id>_ref.csv`, computed
/// independently by `mobman.scenario.reference`), the folder of its experiments' inputs and
/// results (`references/`, written by `make references`) and, for a controller, the paper's
/// errors of its estimates (an FMI-LS-REF parameter set).
pub struct Docs {
    pub readme: &'static str,
    pub reference_csv: &'static str,
    pub drawing: Drawing,
    pub references: &'static str,
    pub estimates: Option<Errors>,
}

/// Which standard an `.fmu` is made for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Edition {
    #[value(name = "2")]
    Fmi2,
    #[value(name = "3")]
    Fmi3,
}

impl Edition {
    /// The model description of `M` in this edition's dialect.
    pub fn model_description<M: Model>(self) -> String {
        match self {
            Edition::Fmi2 => mobman_fmi2::model_description::<M>(),
            Edition::Fmi3 => mobman_fmi3::model_description::<M>(),
        }
    }

    /// The GUID (2.0) or instantiation token (3.0).
    pub fn token<M: Model>(self) -> String {
        match self {
            Edition::Fmi2 => mobman_fmi2::guid::<M>(),
            Edition::Fmi3 => mobman_fmi3::instantiation_token::<M>(),
        }
    }

    /// The `binaries/` folder of `platform` in this edition's names; `None` where the edition
    /// names none (FMI 2.0 has no name for ARM Linux).
    fn folder(self, platform: Platform) -> Option<&'static str> {
        match (self, platform) {
            (Edition::Fmi2, Platform::Linux64) => Some("linux64"),
            (Edition::Fmi2, Platform::Win64) => Some("win64"),
            (Edition::Fmi2, Platform::Aarch64Linux) => None,
            (Edition::Fmi3, Platform::Linux64) => Some("x86_64-linux"),
            (Edition::Fmi3, Platform::Win64) => Some("x86_64-windows"),
            (Edition::Fmi3, Platform::Aarch64Linux) => Some("aarch64-linux"),
        }
    }

    fn name(self) -> &'static str {
        match self {
            Edition::Fmi2 => "FMI 2.0",
            Edition::Fmi3 => "FMI 3.0",
        }
    }
}

fn read_binary(path: &Path) -> std::io::Result<Vec<u8>> {
    std::fs::read(path).map_err(|e| {
        std::io::Error::new(
            e.kind(),
            format!("{}: {e} (build it first: make fmus)", path.display()),
        )
    })
}

/// The platforms an `.fmu` can carry a library for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Platform {
    Linux64,
    Win64,
    Aarch64Linux,
}

impl Platform {
    /// The library's file name as cargo writes it, and its name inside the `.fmu`.
    fn files(self, id: &str) -> (String, String) {
        match self {
            Platform::Win64 => (format!("{id}.dll"), format!("{id}.dll")),
            _ => (format!("lib{id}.so"), format!("{id}.so")),
        }
    }

    fn description(self) -> &'static str {
        match self {
            Platform::Linux64 => "Linux x86-64",
            Platform::Win64 => "Windows x86-64",
            Platform::Aarch64Linux => "Linux AArch64",
        }
    }
}

/// Zips `out/<id>.fmu` of `edition` with the library of each platform in `libraries` (the
/// directory cargo built it in). A platform the edition has no name for is refused.
pub fn package<M: Model>(
    docs: &Docs,
    edition: Edition,
    libraries: &[(Platform, &Path)],
    out: &Path,
    draft: bool,
) -> std::io::Result<PathBuf> {
    let id = M::INFO.model_identifier;
    let xml = edition.model_description::<M>();
    let errors = docs.estimates.map(|f| f());
    let evidence = evidence::files::<M>(Path::new(docs.references), errors.as_deref(), draft)?;
    let mut binaries = Vec::new();
    for &(platform, dir) in libraries {
        let folder = edition.folder(platform).ok_or_else(|| {
            std::io::Error::other(format!(
                "{} defines no binaries folder for {}",
                edition.name(),
                platform.description()
            ))
        })?;
        let (built, inside) = platform.files(id);
        binaries.push((
            format!("binaries/{folder}/{inside}"),
            read_binary(&dir.join(built))?,
        ));
    }
    std::fs::create_dir_all(out)?;
    let path = out.join(format!("{id}.fmu"));
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&path)?);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    let platforms: Vec<&str> = libraries.iter().map(|(p, _)| p.description()).collect();
    let platforms = platforms.join(", ");
    let mut entries = vec![("modelDescription.xml".to_string(), xml.into_bytes())];
    entries.extend(binaries);
    entries.push((
        "documentation/index.html".into(),
        documentation::<M>(docs.readme, &platforms, edition).into_bytes(),
    ));
    entries.push((
        format!("documentation/{id}_ref.csv"),
        docs.reference_csv.as_bytes().to_vec(),
    ));
    entries.push((
        "documentation/frames.svg".into(),
        docs.drawing.frames_svg.as_bytes().to_vec(),
    ));
    // The icon: FMI 2.0's `model.png`; FMI 3.0's `terminalsAndIcons/icon.png` (and `model.png`
    // for importers that look where 2.0 put it).
    entries.push(("model.png".into(), docs.drawing.icon_png.to_vec()));
    if edition == Edition::Fmi3 {
        entries.push((
            "terminalsAndIcons/icon.png".into(),
            docs.drawing.icon_png.to_vec(),
        ));
    }
    entries.extend(evidence);
    for (name, data) in entries {
        zip.start_file(name, opts).map_err(std::io::Error::other)?;
        zip.write_all(&data)?;
    }
    zip.finish().map_err(std::io::Error::other)?;
    Ok(path)
}

/// Writes `dir/<id>.xml`, the model description of `edition` generated from the variable table.
pub fn write_xml<M: Model>(edition: Edition, dir: &Path) -> std::io::Result<PathBuf> {
    std::fs::create_dir_all(dir)?;
    let path = dir.join(format!("{}.xml", M::INFO.model_identifier));
    std::fs::write(&path, edition.model_description::<M>())?;
    Ok(path)
}

/// The command line of an FMU crate's `package-<id>` binary.
#[derive(clap::Parser)]
#[command(about = "Packages one mobman FMU: the .fmu archive, or its modelDescription.xml")]
struct Cli {
    #[command(subcommand)]
    what: What,
}

#[derive(clap::Subcommand)]
enum What {
    /// Zip OUT/<modelIdentifier>.fmu from the built libraries.
    Fmu {
        /// Directory of the linux64 cdylib (lib<id>.so).
        #[arg(long, default_value = "target/release")]
        lib_dir: PathBuf,
        /// Directory of the win64 DLL (<id>.dll); without it the .fmu has no Windows binary.
        #[arg(long)]
        win_lib_dir: Option<PathBuf>,
        /// Directory of the ARM Linux library (lib<id>.so for aarch64-unknown-linux-gnu); FMI
        /// 3.0 only (FMI 2.0 names no such platform).
        #[arg(long)]
        arm_lib_dir: Option<PathBuf>,
        /// Directory the .fmu is written to.
        #[arg(long, default_value = "dist")]
        out: PathBuf,
        /// The FMI edition: 2 (FMI 2.0) or 3 (FMI 3.0).
        #[arg(long, default_value = "2")]
        fmi: Edition,
        /// Leave the experiments' results out (`make references` runs the experiments of
        /// such a draft to write them).
        #[arg(long)]
        draft: bool,
    },
    /// Write OUT/<modelIdentifier>.xml (the checked-in copies: `make model-descriptions`).
    Xml {
        /// Directory the XML is written to.
        #[arg(long, default_value = "modelDescription")]
        out: PathBuf,
        /// The FMI edition: 2 (FMI 2.0) or 3 (FMI 3.0).
        #[arg(long, default_value = "2")]
        fmi: Edition,
    },
}

/// `package-<id> fmu [--fmi 2|3] [--lib-dir DIR] [--win-lib-dir DIR] [--arm-lib-dir DIR]
/// [--out DIR]` or
/// `package-<id> xml [--fmi 2|3] [--out DIR]`; an unknown flag is an error (clap).
pub fn main<M: Model>(docs: &Docs) {
    let cli = <Cli as clap::Parser>::parse();
    let done = match cli.what {
        What::Fmu {
            lib_dir,
            win_lib_dir,
            arm_lib_dir,
            out,
            fmi,
            draft,
        } => {
            let mut libraries = vec![(Platform::Linux64, lib_dir.as_path())];
            if let Some(dir) = &win_lib_dir {
                libraries.push((Platform::Win64, dir.as_path()));
            }
            if let Some(dir) = &arm_lib_dir {
                libraries.push((Platform::Aarch64Linux, dir.as_path()));
            }
            package::<M>(docs, fmi, &libraries, &out, draft)
        }
        What::Xml { out, fmi } => write_xml::<M>(fmi, &out),
    };
    match done {
        Ok(p) => println!("{}", p.display()),
        Err(e) => {
            eprintln!("package-{}: {e}", M::INFO.model_identifier);
            std::process::exit(1);
        }
    }
}

/// An FMU crate's `src/bin/package.rs`: `package_main! { model, readme, reference CSV,
/// drawing [, estimates] }` is the whole binary (its `main` calls [`main`] with those
/// documents; `estimates`, a controller's, is [`diff_errors`] or [`car_errors`]). The
/// experiments' files are the crate's `references/`.
#[macro_export]
macro_rules! package_main {
    ($model:ty, $readme:expr, $csv:expr, $drawing:ident $(, $errors:ident)?) => {
        fn main() {
            let estimates: Option<$crate::Errors> = None;
            $(let estimates: Option<$crate::Errors> = Some($crate::$errors);)?
            let docs = $crate::Docs {
                readme: $readme,
                reference_csv: $csv,
                drawing: $crate::$drawing,
                references: concat!(env!("CARGO_MANIFEST_DIR"), "/references"),
                estimates,
            };
            $crate::main::<$model>(&docs);
        }
    };
}
