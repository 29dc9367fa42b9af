//! The importer meets archives someone else made: each hostile case is refused with its own
//! message, and nothing is written outside the folder it unpacks into.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use gridfmu::fmi::import::Fmu;
use gridfmu::fmi::package::{ExtractLimits, extract_zip_within};
use zip::write::SimpleFileOptions;

use crate::common;

/// The entries of an archive (name, bytes).
fn entries(fmu: &Path) -> Vec<(String, Vec<u8>)> {
    let mut z = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    (0..z.len())
        .map(|i| {
            let mut e = z.by_index(i).unwrap();
            let mut b = Vec::new();
            e.read_to_end(&mut b).unwrap();
            (e.name().unwrap().to_string(), b)
        })
        .collect()
}

/// Write `files` as a zip at `path`, names as given (none sanitised).
fn write(path: &Path, files: &[(String, Vec<u8>)]) {
    let mut z = zip::ZipWriter::new(std::fs::File::create(path).unwrap());
    for (name, bytes) in files {
        z.start_file(name.as_str(), SimpleFileOptions::default())
            .unwrap();
        z.write_all(bytes).unwrap();
    }
    z.finish().unwrap();
}

/// The test controller FMU with `extra` entries added.
fn controller_with(dir: &Path, name: &str, extra: &[(String, Vec<u8>)]) -> PathBuf {
    let mut files = entries(&common::controller_fmu());
    files.extend_from_slice(extra);
    let path = dir.join(name);
    write(&path, &files);
    path
}

fn unique(tag: &str) -> String {
    format!(
        "gridfmu-hostile-{tag}-{}-{}",
        std::process::id(),
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .unwrap()
            .as_nanos()
    )
}

fn load_error(fmu: &Path) -> String {
    match Fmu::load(fmu) {
        Ok(_) => panic!("{} was loaded", fmu.display()),
        Err(e) => e.to_string(),
    }
}

#[test]
fn entries_that_leave_the_folder_are_refused_and_nothing_is_written_outside() {
    let dir = common::temp_dir("hostile-slip");
    // Relative through `..` (from the importer's folder in the temp dir: beside it, and at the
    // root), and absolute.
    let beside = std::env::temp_dir().join(unique("beside"));
    let absolute = std::env::temp_dir().join(unique("absolute"));
    for (k, name) in [
        format!("../{}", beside.file_name().unwrap().to_str().unwrap()),
        format!("resources/../../../{}", unique("root")),
        absolute.to_str().unwrap().to_string(),
    ]
    .into_iter()
    .enumerate()
    {
        let fmu = controller_with(
            &dir,
            &format!("slip{k}.fmu"),
            &[(name.clone(), b"x".to_vec())],
        );
        let err = load_error(&fmu);
        assert!(
            err.contains(&format!("entry `{name}`"))
                && err.contains("leaves the extraction folder"),
            "{name}: {err}"
        );
    }
    assert!(!beside.exists() && !absolute.exists());
    let root_files: Vec<_> = std::fs::read_dir("/")
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| {
            e.file_name()
                .to_string_lossy()
                .starts_with("gridfmu-hostile-")
        })
        .collect();
    assert!(root_files.is_empty(), "{root_files:?}");
}

#[test]
fn a_symbolic_link_entry_is_refused() {
    let dir = common::temp_dir("hostile-link");
    let mut files = entries(&common::controller_fmu());
    let path = dir.join("link.fmu");
    let mut z = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
    // The link first, then a file "through" it: what zip-slip-by-symlink needs.
    z.add_symlink("resources/escape", "/tmp", SimpleFileOptions::default())
        .unwrap();
    files.push((
        "resources/escape/gridfmu-through-link".into(),
        b"x".to_vec(),
    ));
    for (name, bytes) in &files {
        z.start_file(name.as_str(), SimpleFileOptions::default())
            .unwrap();
        z.write_all(bytes).unwrap();
    }
    z.finish().unwrap();
    let err = load_error(&path);
    assert!(
        err.contains("entry `resources/escape`") && err.contains("is a symbolic link"),
        "{err}"
    );
    assert!(!Path::new("/tmp/gridfmu-through-link").exists());
}

#[test]
fn a_name_that_appears_twice_is_refused_not_overwritten() {
    let dir = common::temp_dir("hostile-twice");
    let fmu = controller_with(
        &dir,
        "twice.fmu",
        &[
            ("resources/a.txt".into(), b"first".to_vec()),
            ("resources/./a.txt".into(), b"second".to_vec()),
        ],
    );
    let err = load_error(&fmu);
    assert!(err.contains("appears twice in the archive"), "{err}");
}

/// A zip bomb: the limits count inflated bytes, not what the archive declares. Shown with a small
/// limit (the importer's default is 2 GiB).
#[test]
fn inflating_beyond_the_limits_is_refused() {
    let dir = common::temp_dir("hostile-bomb");
    let bomb = dir.join("bomb.zip");
    write(
        &bomb,
        &[
            ("small".into(), vec![0; 1000]),
            ("zeros".into(), vec![0; 8 << 20]),
        ],
    );
    assert!(std::fs::metadata(&bomb).unwrap().len() < 100_000);
    let limits = ExtractLimits {
        max_total_bytes: 1 << 20,
        max_entries: 100,
    };
    let out = dir.join("out");
    std::fs::create_dir_all(&out).unwrap();
    let err = extract_zip_within(&bomb, &out, limits)
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("entry `zeros`") && err.contains("beyond the limit of 1048576 bytes"),
        "{err}"
    );
    assert!(!out.join("zeros").exists(), "the partial file is removed");
    let many: Vec<(String, Vec<u8>)> = (0..101).map(|k| (format!("f{k}"), vec![])).collect();
    write(&bomb, &many);
    let err = extract_zip_within(&bomb, &dir.join("out2"), limits)
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("101 entries") && err.contains("limit of 100"),
        "{err}"
    );
    assert_eq!(ExtractLimits::default().max_total_bytes, 2 << 30);
}

/// The archive with its modelDescription.xml replaced.
fn with_description(dir: &Path, name: &str, xml: &str) -> PathBuf {
    let files: Vec<(String, Vec<u8>)> = entries(&common::controller_fmu())
        .into_iter()
        .map(|(n, b)| {
            if n == "modelDescription.xml" {
                (n, xml.as_bytes().to_vec())
            } else {
                (n, b)
            }
        })
        .collect();
    let path = dir.join(name);
    write(&path, &files);
    path
}

fn description() -> String {
    let files = entries(&common::controller_fmu());
    let (_, b) = files
        .iter()
        .find(|(n, _)| n == "modelDescription.xml")
        .unwrap();
    String::from_utf8(b.clone()).unwrap()
}

#[test]
fn hostile_model_descriptions_are_refused_with_their_reason() {
    let dir = common::temp_dir("hostile-xml");
    let xml = description();
    // Deeply nested elements (a parser that recurses overflows its stack on these).
    let deep = format!("{}{}", "<x>".repeat(100_000), "</x>".repeat(100_000));
    let nested = xml.replacen(
        "</fmiModelDescription>",
        &format!("<VendorAnnotations><Tool name=\"t\">{deep}</Tool></VendorAnnotations></fmiModelDescription>"),
        1,
    );
    let err = load_error(&with_description(&dir, "deep.fmu", &nested));
    assert!(err.contains("nested deeper than"), "{err}");
    // Huge: beyond the size limit of a model description.
    let padding = " ".repeat(65 << 20);
    let huge = xml.replacen(
        "</fmiModelDescription>",
        &format!("{padding}</fmiModelDescription>"),
        1,
    );
    let err = load_error(&with_description(&dir, "huge.fmu", &huge));
    assert!(
        err.contains("modelDescription.xml is") && err.contains("limit"),
        "{err}"
    );
    // Two variables of one name.
    let first = xml.find("<ScalarVariable").unwrap();
    let end = first + xml[first..].find("</ScalarVariable>").unwrap() + "</ScalarVariable>".len();
    let var = &xml[first..end];
    let twice = xml.replacen(var, &format!("{var}\n{var}"), 1);
    let name = var
        .split("name=\"")
        .nth(1)
        .unwrap()
        .split('"')
        .next()
        .unwrap();
    let err = load_error(&with_description(&dir, "twice.fmu", &twice));
    assert!(
        err.contains(&format!("`{name}`")) && err.contains("declared twice"),
        "{err}"
    );
}

#[test]
fn a_missing_binary_and_a_partial_abi_are_named() {
    let dir = common::temp_dir("hostile-binary");
    let files = entries(&common::controller_fmu());
    let (so, _) = files
        .iter()
        .find(|(n, _)| n.starts_with("binaries/linux64/"))
        .unwrap()
        .clone();
    let without: Vec<_> = files.iter().filter(|(n, _)| *n != so).cloned().collect();
    let path = dir.join("nobinary.fmu");
    write(&path, &without);
    let err = load_error(&path);
    assert!(
        err.contains(
            "no binary for linux64 (expected binaries/linux64/RobustExcitation.so; binaries for: none)"
        ),
        "{err}"
    );
    // Only another platform's binary: the error says which platforms the FMU serves.
    let mut win_only = without.clone();
    win_only.push((
        "binaries/win64/RobustExcitation.dll".to_string(),
        b"MZ".to_vec(),
    ));
    let path = dir.join("winonly.fmu");
    write(&path, &win_only);
    let err = load_error(&path);
    assert!(err.contains("binaries for: win64)"), "{err}");
    // A library with only part of the 34 functions.
    let c = dir.join("partial.c");
    std::fs::write(
        &c,
        "const char* fmi2GetTypesPlatform(void) { return \"default\"; }\n\
         const char* fmi2GetVersion(void) { return \"2.0\"; }\n",
    )
    .unwrap();
    let lib = dir.join("partial.so");
    let ok = std::process::Command::new("gcc")
        .args(["-shared", "-fPIC", "-o"])
        .arg(&lib)
        .arg(&c)
        .status()
        .expect("gcc");
    assert!(ok.success());
    let mut partial: Vec<_> = without;
    partial.push((so.clone(), std::fs::read(&lib).unwrap()));
    let path = dir.join("partial.fmu");
    write(&path, &partial);
    let err = load_error(&path);
    assert!(err.contains("undefined symbol fmi2"), "{err}");
}
