//! `fmuResourceLocation` (an RFC 3986 `file` URI, FMI 2.0 §2.1.5) to a path and back, in the
//! forms of both path styles, so that each is tested on either platform.
//!
//! POSIX: `file:///a/b%20c`, `file:/a/b`, `file://localhost/a/b` → `/a/b c`; another host is
//! refused. Windows (RFC 8089 appendix E): `file:///C:/a/b` → `C:\a\b`,
//! `file://server/share/a` and `file:////server/share/a` → `\\server\share\a` (UNC). Percent
//! escapes are decoded in both. A plain absolute path, which some hosts pass, is taken as it is.

use std::path::PathBuf;

/// How the platform spells paths.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PathStyle {
    /// `/a/b`.
    Posix,
    /// `C:\a\b` and `\\server\share\a`.
    Windows,
}

impl PathStyle {
    /// The style of the platform this code runs on.
    pub const HOST: PathStyle = if cfg!(windows) {
        PathStyle::Windows
    } else {
        PathStyle::Posix
    };
}

/// The resource folder named by `uri`, in the host's path style; `None` for another scheme, a
/// remote host (POSIX), a relative path or a malformed escape.
pub fn resource_path(uri: &str) -> Option<PathBuf> {
    resource_path_in(uri, PathStyle::HOST).map(PathBuf::from)
}

/// [`resource_path`] in a given path style.
pub fn resource_path_in(uri: &str, style: PathStyle) -> Option<String> {
    match style {
        PathStyle::Posix => posix_path(uri),
        PathStyle::Windows => windows_path(uri),
    }
}

fn posix_path(uri: &str) -> Option<String> {
    let rest = if let Some(r) = uri.strip_prefix("file://") {
        if let Some(r) = r.strip_prefix("localhost") {
            r
        } else if r.starts_with('/') {
            r
        } else {
            return None; // file://host/… on another host
        }
    } else if let Some(r) = uri.strip_prefix("file:") {
        r
    } else {
        uri
    };
    if !rest.starts_with('/') {
        return None;
    }
    percent_decode(rest)
}

/// `C:` at the start of `s`.
fn has_drive(s: &str) -> bool {
    let b = s.as_bytes();
    b.len() >= 2 && b[0].is_ascii_alphabetic() && b[1] == b':' && (b.len() == 2 || b[2] == b'/')
}

fn windows_path(uri: &str) -> Option<String> {
    let Some(after_scheme) = uri.strip_prefix("file:") else {
        // A plain path: `C:\a`, `C:/a` or `\\server\share`.
        let s = uri.replace('/', "\\");
        let b = s.as_bytes();
        let drive = b.len() >= 3 && b[0].is_ascii_alphabetic() && b[1] == b':' && b[2] == b'\\';
        return (drive || s.starts_with("\\\\")).then_some(s);
    };
    let decoded = percent_decode(after_scheme)?;
    let to_windows = |s: &str| s.replace('/', "\\");
    if let Some(r) = decoded.strip_prefix("////") {
        // file:////server/share/a (a UNC path written after an empty authority)
        return unc(r).map(|p| to_windows(&p));
    }
    if let Some(r) = decoded.strip_prefix("//") {
        // An authority: empty or localhost (then a drive path), else a UNC server.
        let (host, path) = match r.find('/') {
            Some(i) => (&r[..i], &r[i..]),
            None => (r, ""),
        };
        if host.is_empty() || host.eq_ignore_ascii_case("localhost") {
            let p = path.strip_prefix('/')?;
            return has_drive(p).then(|| to_windows(p));
        }
        return unc(r).map(|p| to_windows(&p));
    }
    // file:/C:/a or file:C:/a
    let p = decoded.strip_prefix('/').unwrap_or(&decoded);
    has_drive(p).then(|| to_windows(p))
}

/// `server/share/rest` → `//server/share/rest` (a share is required).
fn unc(r: &str) -> Option<String> {
    let mut parts = r.splitn(3, '/');
    let server = parts.next().filter(|s| !s.is_empty())?;
    let share = parts.next().filter(|s| !s.is_empty())?;
    Some(match parts.next() {
        Some(rest) => format!("//{server}/{share}/{rest}"),
        None => format!("//{server}/{share}"),
    })
}

fn percent_decode(s: &str) -> Option<String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = b.get(i + 1..i + 3)?;
            let hex = std::str::from_utf8(hex).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

/// Encode a path of the host's style as a `file` URI.
pub fn file_uri(path: &std::path::Path) -> String {
    file_uri_in(&path.to_string_lossy(), PathStyle::HOST)
}

/// Encode a path as a `file` URI (percent-escaping what RFC 3986 does not allow in a path):
/// `/a/b` → `file:///a/b`; `C:\a` → `file:///C:/a`; `\\server\share\a` → `file://server/share/a`.
/// Windows' verbatim prefixes (`\\?\C:\…`, `\\?\UNC\server\…`, from `canonicalize`) are dropped.
pub fn file_uri_in(path: &str, style: PathStyle) -> String {
    let (authority, path) = match style {
        PathStyle::Posix => (String::new(), path.to_string()),
        PathStyle::Windows => {
            let p = path.replace('\\', "/");
            let p = if let Some(r) = p.strip_prefix("//?/UNC/") {
                format!("//{r}")
            } else if let Some(r) = p.strip_prefix("//?/") {
                r.to_string()
            } else {
                p
            };
            if let Some(r) = p.strip_prefix("//") {
                let (server, rest) = r.split_at(r.find('/').unwrap_or(r.len()));
                (server.to_string(), rest.to_string())
            } else {
                (String::new(), format!("/{p}"))
            }
        }
    };
    let mut s = format!("file://{authority}");
    for &c in path.as_bytes() {
        if c.is_ascii_alphanumeric() || b"/-._~!$&'()*+,;=:@".contains(&c) {
            s.push(c as char);
        } else {
            s.push_str(&format!("%{c:02X}"));
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn posix(s: &str) -> Option<String> {
        resource_path_in(s, PathStyle::Posix)
    }

    fn windows(s: &str) -> Option<String> {
        resource_path_in(s, PathStyle::Windows)
    }

    #[test]
    fn decodes_the_posix_forms_hosts_send() {
        assert_eq!(
            posix("file:///tmp/a%20b/resources/").as_deref(),
            Some("/tmp/a b/resources/")
        );
        assert_eq!(posix("file:/tmp/x").as_deref(), Some("/tmp/x"));
        assert_eq!(posix("file://localhost/tmp/x").as_deref(), Some("/tmp/x"));
        assert_eq!(posix("/tmp/x").as_deref(), Some("/tmp/x"));
        assert_eq!(posix("http://x/y"), None);
        assert_eq!(posix("file://otherhost/x"), None);
        assert_eq!(posix("file:///bad%2"), None);
        assert_eq!(posix("file:///bad%zz"), None);
        assert_eq!(posix("relative/x"), None);
    }

    #[test]
    fn decodes_the_windows_forms_hosts_send() {
        let w = |s: &str| windows(s);
        // What Wine's and Windows' hosts pass for a drive path (fmpy: Path.as_uri()).
        assert_eq!(
            w("file:///Z:/tmp/a%20b/resources").as_deref(),
            Some("Z:\\tmp\\a b\\resources")
        );
        assert_eq!(w("file:/C:/x/").as_deref(), Some("C:\\x\\"));
        assert_eq!(w("file://localhost/C:/x").as_deref(), Some("C:\\x"));
        assert_eq!(w("file:C:/x").as_deref(), Some("C:\\x"));
        // UNC, with the server as the authority or after four slashes.
        assert_eq!(
            w("file://server/share/dir/res").as_deref(),
            Some("\\\\server\\share\\dir\\res")
        );
        assert_eq!(
            w("file:////server/share/dir").as_deref(),
            Some("\\\\server\\share\\dir")
        );
        // Plain paths.
        assert_eq!(w("C:\\x\\res").as_deref(), Some("C:\\x\\res"));
        assert_eq!(w("C:/x").as_deref(), Some("C:\\x"));
        assert_eq!(w("\\\\srv\\sh\\x").as_deref(), Some("\\\\srv\\sh\\x"));
        // Refused: the POSIX reading of a drive URI, no drive, no share, bad escapes.
        assert_eq!(w("file:///tmp/x"), None);
        assert_eq!(w("file://server"), None);
        assert_eq!(w("file://server/"), None);
        assert_eq!(w("file:///C:/bad%zz"), None);
        assert_eq!(w("http://x/C:/y"), None);
        assert_eq!(w("relative\\x"), None);
    }

    #[test]
    fn round_trips_odd_paths_in_both_styles() {
        let path = "/tmp/with space/ünï%code#/";
        let uri = file_uri_in(path, PathStyle::Posix);
        assert_eq!(posix(&uri).as_deref(), Some(path));
        for path in [
            "C:\\Users\\a b\\ünï%#\\resources",
            "\\\\server\\share\\x y\\resources",
        ] {
            let uri = file_uri_in(path, PathStyle::Windows);
            assert_eq!(windows(&uri).as_deref(), Some(path), "{uri}");
        }
        assert_eq!(
            file_uri_in("C:\\a b", PathStyle::Windows),
            "file:///C:/a%20b"
        );
        assert_eq!(
            file_uri_in("\\\\?\\C:\\a", PathStyle::Windows),
            "file:///C:/a"
        );
        assert_eq!(
            file_uri_in("\\\\?\\UNC\\srv\\sh\\a", PathStyle::Windows),
            "file://srv/sh/a"
        );
        let here = std::env::temp_dir();
        assert_eq!(resource_path(&file_uri(&here)), Some(here));
    }
}
