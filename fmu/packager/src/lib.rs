//! Packaging of the three FMUs: `modelDescription.xml` from each variable table, an HTML page of
//! documentation, and the `.fmu` zip with the release binary.

use mobman_fmi2::{model_description, Causality, Model, Start, Variable};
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
        (Causality::Output, _) => String::new(),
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

/// `documentation/index.html`: what the FMU computes (its readme) and the variable table.
pub fn documentation<M: Model>(readme: &str) -> String {
    let info = M::info();
    let rows: String = M::variables().iter().map(variable_row).collect();
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head><meta charset=\"utf-8\"><title>{id}</title>\n\
         <style>body{{font-family:sans-serif;max-width:60em;margin:2em auto}}td,th{{padding:2px 8px;text-align:left}}\
         tr:nth-child(even){{background:#f4f4f4}}pre{{white-space:pre-wrap}}</style></head>\n<body>\n\
         <h1>{id}</h1>\n<p>{name}. {descr}</p>\n<p>GUID <code>{guid}</code>; FMI 2.0 Co-Simulation, linux64.</p>\n\
         <h2>What it computes</h2>\n<pre>{readme}</pre>\n<h2>Variables</h2>\n\
         <table>\n<tr><th>name</th><th>vr</th><th>causality</th><th>unit</th><th>start</th><th>description</th></tr>\n{rows}</table>\n\
         </body>\n</html>\n",
        id = escape(info.model_identifier),
        name = escape(info.model_name),
        descr = escape(info.description),
        guid = mobman_fmi2::guid::<M>(),
        readme = escape(readme),
    )
}

/// Writes `xml_dir/<id>.xml` and zips `out/<id>.fmu` with the library `lib_dir/<library>`.
pub fn package<M: Model>(
    readme: &str,
    library: &str,
    lib_dir: &Path,
    out: &Path,
    xml_dir: &Path,
) -> std::io::Result<PathBuf> {
    let id = M::info().model_identifier;
    let xml = model_description::<M>();
    std::fs::create_dir_all(xml_dir)?;
    std::fs::write(xml_dir.join(format!("{id}.xml")), &xml)?;
    let lib = lib_dir.join(library);
    let binary = std::fs::read(&lib).map_err(|e| {
        std::io::Error::new(
            e.kind(),
            format!(
                "{}: {e} (build it first: cargo build --release)",
                lib.display()
            ),
        )
    })?;
    std::fs::create_dir_all(out)?;
    let path = out.join(format!("{id}.fmu"));
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&path)?);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    let entries: [(String, Vec<u8>); 3] = [
        ("modelDescription.xml".into(), xml.into_bytes()),
        (format!("binaries/linux64/{id}.so"), binary),
        (
            "documentation/index.html".into(),
            documentation::<M>(readme).into_bytes(),
        ),
    ];
    for (name, data) in entries {
        zip.start_file(name, opts).map_err(std::io::Error::other)?;
        zip.write_all(&data)?;
    }
    zip.finish().map_err(std::io::Error::other)?;
    Ok(path)
}

/// The command line of an FMU crate's `package-<id>` binary:
/// `[--lib-dir target/release] [--out dist] [--write-xml modelDescription]`.
pub fn main<M: Model>(readme: &str, library: &str) {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let get = |flag: &str, default: &str| {
        args.iter()
            .position(|a| a == flag)
            .and_then(|i| args.get(i + 1))
            .map_or_else(|| PathBuf::from(default), PathBuf::from)
    };
    let (lib_dir, out, xml_dir) = (
        get("--lib-dir", "target/release"),
        get("--out", "dist"),
        get("--xml-dir", "modelDescription"),
    );
    match package::<M>(readme, library, &lib_dir, &out, &xml_dir) {
        Ok(p) => println!("{}", p.display()),
        Err(e) => {
            eprintln!("package-{}: {e}", M::info().model_identifier);
            std::process::exit(1);
        }
    }
}
