//! `file:` URIs (RFC 8089) both ways: FMI 2.0 passes the resources folder as one
//! (`fmuResourceLocation`), and the test importers make one. Only local files are meant, so the
//! percent-escapes and a drive letter are the whole of it: the `url` crate's internationalized
//! domain names (25 crates of Unicode tables, compiled for every target) would never run.

#[cfg(not(unix))]
use percent_encoding::utf8_percent_encode;
use percent_encoding::{percent_decode_str, AsciiSet, NON_ALPHANUMERIC};
use std::path::{Path, PathBuf};

/// What a path keeps unescaped in a URI: RFC 3986's unreserved characters, the separator and
/// the drive letter's colon; the rest (space, `%`, `#`, `?`, non-ASCII) is percent-encoded.
const PATH: &AsciiSet = &NON_ALPHANUMERIC
    .remove(b'-')
    .remove(b'.')
    .remove(b'_')
    .remove(b'~')
    .remove(b'/')
    .remove(b':');

/// Decodes `file:///path`, `file:/path` and `file://localhost/path` (percent-escapes included;
/// on Windows also `file:///C:/path` and `file://host/share/path`). A query or a fragment is
/// ignored, as for any file URI.
pub fn resource_path(uri: &str) -> Result<PathBuf, String> {
    let not_a_file = || format!("fmuResourceLocation \"{uri}\" is not a file URI");
    let rest = match uri.get(..5) {
        Some(scheme) if scheme.eq_ignore_ascii_case("file:") => &uri[5..],
        _ => return Err(not_a_file()),
    };
    let rest = rest.split(['?', '#']).next().unwrap_or_default();
    let (host, path) = match rest.strip_prefix("//") {
        Some(after) => after.split_at(after.find('/').unwrap_or(after.len())),
        None => ("", rest),
    };
    let local = host.is_empty() || host.eq_ignore_ascii_case("localhost");
    let no_path = || format!("fmuResourceLocation \"{uri}\" names no local path");
    if path.is_empty() {
        return Err(no_path());
    }
    let bytes: Vec<u8> = percent_decode_str(path).collect();
    native_path(if local { None } else { Some(host) }, bytes).ok_or_else(no_path)
}

#[cfg(unix)]
fn native_path(host: Option<&str>, bytes: Vec<u8>) -> Option<PathBuf> {
    use std::os::unix::ffi::OsStringExt;
    // A path of another machine cannot be opened here; a relative one is not a file URI's.
    (host.is_none() && bytes.first() == Some(&b'/'))
        .then(|| PathBuf::from(std::ffi::OsString::from_vec(bytes)))
}

#[cfg(not(unix))]
fn native_path(host: Option<&str>, bytes: Vec<u8>) -> Option<PathBuf> {
    let path = String::from_utf8(bytes).ok()?;
    windows_path(host, &path).map(PathBuf::from)
}

/// The Windows path of a decoded URI path (`/C:/dir` or `C:/dir` is `C:\dir`, `C|` an old
/// spelling of `C:`; a host `h` and `/share/dir` is `\\h\share\dir`); `None` for a path with
/// neither a drive nor a host, which names no file. Platform-independent so that Linux tests it.
pub fn windows_path(host: Option<&str>, path: &str) -> Option<String> {
    let native = |p: &str| p.replace('/', "\\");
    if let Some(h) = host {
        return Some(format!("\\\\{h}{}", native(path)));
    }
    let p = path.strip_prefix('/').unwrap_or(path);
    let b = p.as_bytes();
    let drive = b.len() >= 2 && b[0].is_ascii_alphabetic() && (b[1] == b':' || b[1] == b'|');
    if !drive || (b.len() > 2 && b[2] != b'/' && b[2] != b'\\') {
        return None;
    }
    let rest = if b.len() > 2 { &p[2..] } else { "\\" };
    Some(format!("{}:{}", &p[..1], native(rest)))
}

/// The `file:` URI of the absolute directory `dir`, with a trailing slash (as importers pass
/// `fmuResourceLocation`): `file:///tmp/a%20b/`, `file:///C:/dir/` on Windows.
pub fn directory_uri(dir: &Path) -> String {
    let encoded = encoded_path(dir);
    let trimmed = encoded.trim_end_matches('/');
    // A UNC `//host/share` is the authority and its path; `/tmp` and `C:/dir` have no host.
    let rooted = trimmed.starts_with('/') || trimmed.is_empty();
    let lead = match (trimmed.starts_with("//"), rooted) {
        (true, _) => "",
        (false, true) => "//",
        (false, false) => "///",
    };
    format!("file:{lead}{trimmed}/")
}

#[cfg(unix)]
fn encoded_path(dir: &Path) -> String {
    use std::os::unix::ffi::OsStrExt;
    percent_encoding::percent_encode(dir.as_os_str().as_bytes(), PATH).to_string()
}

#[cfg(not(unix))]
fn encoded_path(dir: &Path) -> String {
    let text = dir.to_string_lossy().replace('\\', "/");
    utf8_percent_encode(&text, PATH).to_string()
}
