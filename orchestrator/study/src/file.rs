//! The study file and `--set`: reading a [`StudyConfig`] from TOML, layered over the embedded
//! defaults, with errors that name the file and line; and the commented template
//! (`--write-config`) and the docs' key table, both generated from the types' schema.
//!
//! One rule of precedence: **embedded defaults < study file < `--set KEY=VALUE` < the
//! command line's shortcuts** (`--speeds`, `--bridge`, …, applied by the caller on the typed
//! configuration). `--set` takes any dotted key of the file and a TOML value
//! (`--set road.realizations=1`, `--set 'speeds=[60, 70]'`, `--set bridge.kind="fe"`); a value
//! that is not TOML is taken as a string (`--set bridge.kind=fe`).
//!
//! Lengths take a unit (`"112.5ft"`, `"34.29m"`, `"6.96in"`) or are a bare number in metres
//! ([`crate::units::LENGTH_RULE`]); speeds take a unit (`"60km/h"`) or are a bare number in
//! mph ([`crate::units::SPEED_RULE`]); every other value is SI (N·m, kg/m³, N/m, N·s/m, s).

use std::fmt::Write;
use std::path::{Path, PathBuf};

use serde::Deserialize;
use serde_json::Value as Json;

use crate::config::{StudyConfig, StudyError};

/// A study file or `--set` that cannot be used, with where.
#[derive(Debug, thiserror::Error)]
pub enum FileError {
    /// The file could not be read.
    #[error("reading the study file {}: {cause}", path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// The OS error.
        cause: std::io::Error,
    },
    /// Something at a line of the file is wrong.
    #[error("{}:{line}: {message}", path.display())]
    At {
        /// The file.
        path: PathBuf,
        /// Line (from 1).
        line: usize,
        /// What is wrong, naming the key.
        message: String,
    },
    /// A `--set` is malformed, or the keys it set do not fit the schema.
    #[error("--set {set}: {message}")]
    Set {
        /// The `--set` arguments concerned.
        set: String,
        /// What is wrong.
        message: String,
    },
}

/// A configuration read from a study file and `--set`, which remembers where each key came
/// from to locate a later range error.
#[derive(Debug, Clone)]
pub struct Loaded {
    /// The configuration.
    pub config: StudyConfig,
    /// What was read other than written, for the user (a speed listed twice runs once).
    pub notes: Vec<String>,
    path: Option<PathBuf>,
    text: String,
    set_keys: Vec<String>,
}

/// 1-based line of byte `offset` in `text`.
fn line_of(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].matches('\n').count() + 1
}

/// The line of the dotted `key` in `text`: `key = …` under its `[table]`, or written dotted
/// from a table above it.
fn line_of_key(text: &str, key: &str) -> Option<usize> {
    let mut table = String::new();
    for (i, line) in text.lines().enumerate() {
        let t = line.split('#').next().unwrap_or("").trim();
        if t.starts_with('[') && t.ends_with(']') {
            table = t.trim_matches(|c| c == '[' || c == ']').trim().to_owned();
            continue;
        }
        let Some((k, _)) = t.split_once('=') else {
            continue;
        };
        let k = k.trim().trim_matches('"');
        let full = if table.is_empty() {
            k.to_owned()
        } else {
            format!("{table}.{k}")
        };
        if full == key {
            return Some(i + 1);
        }
    }
    None
}

/// The `[table]` whose body holds line `line` (empty at the top level).
fn table_at(text: &str, line: usize) -> String {
    text.lines()
        .take(line)
        .filter_map(|l| {
            let t = l.trim();
            (t.starts_with('[') && t.ends_with(']'))
                .then(|| t.trim_matches(|c| c == '[' || c == ']').trim().to_owned())
        })
        .last()
        .unwrap_or_default()
}

/// A deserialization error of the file, at the line of the key it is about.
fn file_error(path: &Path, text: &str, e: &toml::de::Error) -> FileError {
    let mut line = line_of(text, e.span().map_or(0, |s| s.start));
    let table = table_at(text, line);
    let mut message = e.message().trim().to_owned();
    if let Some(rest) = message.strip_prefix("unknown field `") {
        let name = rest.split('`').next().unwrap_or_default();
        let key = if table.is_empty() {
            name.to_owned()
        } else {
            format!("{table}.{name}")
        };
        line = line_of_key(text, &key).unwrap_or(line);
        let expected = rest.split_once(", expected ").map_or("", |(_, e)| e);
        message = format!("unknown key {key} (expected {expected})");
    } else if !table.is_empty() {
        // A value refused inside a table: the line of the quoted value, if it is quoted.
        let quoted = message.split('"').nth(1).map(|q| format!("\"{q}\""));
        if let Some(q) = quoted.filter(|q| q.len() > 2) {
            line = text
                .lines()
                .enumerate()
                .skip(line.saturating_sub(1))
                .find(|(_, l)| l.contains(q.as_str()))
                .map_or(line, |(i, _)| i + 1);
        }
        message = format!("[{table}]: {message}");
    }
    FileError::At {
        path: path.to_owned(),
        line,
        message,
    }
}

/// `KEY=VALUE` into the dotted key and its TOML value (a bare word is a string).
fn parse_set(set: &str) -> Result<(Vec<String>, toml::Value), FileError> {
    let bad = |message: &str| FileError::Set {
        set: set.to_owned(),
        message: message.to_owned(),
    };
    let (key, value) = set
        .split_once('=')
        .ok_or_else(|| bad("expected KEY=VALUE (a dotted key of the study file)"))?;
    let path: Vec<String> = key.trim().split('.').map(|k| k.trim().to_owned()).collect();
    if path.iter().any(String::is_empty) {
        return Err(bad("the key is empty"));
    }
    let value = match toml::from_str::<toml::Table>(&format!("v = {value}")) {
        Ok(mut t) => t.remove("v").ok_or_else(|| bad("no value"))?,
        Err(_) => toml::Value::String(value.trim().to_owned()),
    };
    Ok((path, value))
}

/// Put `value` at the dotted `path` of `table`, making the tables on the way.
fn insert(table: &mut toml::Table, path: &[String], value: toml::Value) -> Result<(), String> {
    let (last, tables) = path.split_last().ok_or("the key is empty")?;
    let mut at = table;
    for (i, name) in tables.iter().enumerate() {
        let entry = at
            .entry(name.clone())
            .or_insert_with(|| toml::Value::Table(toml::Table::new()));
        at = entry
            .as_table_mut()
            .ok_or_else(|| format!("{} is not a table", path[..=i].join(".")))?;
    }
    at.insert(last.clone(), value);
    Ok(())
}

/// Largest study file read (a study file is a few KiB; a thousand times that is a mistake
/// or an attack).
pub const MAX_STUDY_FILE_BYTES: u64 = 4 << 20;

/// Read the study file `path` (none: the embedded defaults) and apply `sets` (`KEY=VALUE`).
///
/// # Errors
/// The file cannot be read, or a key is unknown, of the wrong type or of another kind
/// (naming the file, line and key); a `--set` is malformed or does not fit. Ranges are
/// checked by [`StudyConfig::validate`] and located with [`Loaded::locate`].
pub fn load(path: Option<&Path>, sets: &[String]) -> Result<Loaded, FileError> {
    let text = match path {
        // A regular file of at most MAX_STUDY_FILE_BYTES: `--config /dev/zero` or a 100 MB
        // file is refused before it is read, not after it took gigabytes.
        Some(path) => orchestrator::confine::read_text_capped(
            path,
            orchestrator::fmu::ByteSize(MAX_STUDY_FILE_BYTES),
            "no option: a study file is a few KiB",
        )
        .map_err(|e| FileError::Read {
            path: path.to_owned(),
            cause: std::io::Error::other(e),
        })?,
        None => String::new(),
    };
    parse(path, text, sets)
}

/// [`load`] of `text`, the contents of the study file `path` (none: the embedded defaults).
///
/// # Errors
/// As [`load`], but for reading the file.
pub fn parse(path: Option<&Path>, text: String, sets: &[String]) -> Result<Loaded, FileError> {
    let shown = path.unwrap_or(Path::new("(defaults)"));
    // The file alone first, so that its errors carry its lines.
    let mut config: StudyConfig =
        toml::from_str(&text).map_err(|e| file_error(shown, &text, &e))?;
    let mut set_keys = Vec::new();
    if !sets.is_empty() {
        let mut table: toml::Table =
            toml::from_str(&text).map_err(|e| file_error(shown, &text, &e))?;
        for set in sets {
            let (key, value) = parse_set(set)?;
            insert(&mut table, &key, value).map_err(|message| FileError::Set {
                set: set.clone(),
                message,
            })?;
            set_keys.push(key.join("."));
        }
        config =
            StudyConfig::deserialize(toml::Value::Table(table)).map_err(|e| FileError::Set {
                set: sets.join(" --set "),
                message: e.message().trim().to_owned(),
            })?;
    }
    if let Some(dir) = path.and_then(Path::parent)
        && !set_keys.iter().any(|k| k.starts_with("vehicle"))
    {
        config.vehicle.resolve_paths(dir);
    }
    let notes = config
        .normalize()
        .into_iter()
        .map(|v| {
            format!(
                "speed {} mph is listed more than once: it runs once and is counted once",
                crate::units::speed_text(v)
            )
        })
        .collect();
    Ok(Loaded {
        config,
        notes,
        path: path.map(Path::to_owned),
        text,
        set_keys,
    })
}

impl Loaded {
    /// A range error of the configuration at its file and line, when the file gave the key
    /// and no `--set` replaced it.
    pub fn locate(&self, error: &StudyError) -> Option<FileError> {
        let StudyError::InvalidOption { name, reason, .. } = error else {
            return None;
        };
        let path = self.path.as_ref()?;
        let replaced = |k: &String| name == k || name.starts_with(&format!("{k}."));
        if self.set_keys.iter().any(replaced) {
            return None;
        }
        let line = line_of_key(&self.text, name)?;
        let raw = self.text.lines().nth(line - 1)?.split_once('=')?.1;
        let raw = raw.split(" #").next().unwrap_or(raw).trim();
        Some(FileError::At {
            path: path.clone(),
            line,
            message: format!("{name} = {raw}: {reason}"),
        })
    }
}

/// The generated schema of [`StudyConfig`] as JSON.
fn schema() -> Json {
    serde_json::to_value(schemars::schema_for!(StudyConfig)).unwrap_or(Json::Null)
}

/// `schema` with its `$ref` followed.
fn resolve<'a>(root: &'a Json, schema: &'a Json) -> &'a Json {
    match schema.get("$ref").and_then(Json::as_str) {
        Some(r) => r
            .strip_prefix("#/$defs/")
            .and_then(|name| root.get("$defs")?.get(name))
            .unwrap_or(schema),
        None => schema,
    }
}

/// The properties of an object schema (its own, its `$ref`'s and its `allOf`'s), in order,
/// each with its description.
fn properties(root: &Json, schema: &Json) -> Vec<(String, Json)> {
    let mut out: Vec<(String, Json)> = Vec::new();
    let mut add = |s: &Json| {
        if let Some(map) = s.get("properties").and_then(Json::as_object) {
            for (k, v) in map {
                if !out.iter().any(|(name, _)| name == k) {
                    out.push((k.clone(), v.clone()));
                }
            }
        }
    };
    add(schema);
    add(resolve(root, schema));
    for part in schema
        .get("allOf")
        .and_then(Json::as_array)
        .into_iter()
        .flatten()
    {
        add(resolve(root, part));
    }
    out
}

/// The description of a property (beside its `$ref`, or on the type it names).
fn description(root: &Json, schema: &Json) -> String {
    schema
        .get("description")
        .or_else(|| resolve(root, schema).get("description"))
        .and_then(Json::as_str)
        .unwrap_or_default()
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
}

/// The variants of a tagged enum's schema: (kind, description, schema).
fn variants(root: &Json, schema: &Json) -> Vec<(String, String, Json)> {
    let s = resolve(root, schema);
    s.get("oneOf")
        .and_then(Json::as_array)
        .into_iter()
        .flatten()
        .filter_map(|v| {
            let kind = properties(root, v)
                .into_iter()
                .find(|(k, _)| k == "kind")?
                .1;
            let name = kind
                .get("const")
                .or_else(|| kind.get("enum")?.get(0))?
                .as_str()?
                .to_owned();
            Some((name, description(root, v), v.clone()))
        })
        .collect()
}

/// A JSON value as TOML text.
fn toml_text(v: &Json) -> String {
    match v {
        Json::Array(items) => format!(
            "[{}]",
            items.iter().map(toml_text).collect::<Vec<_>>().join(", ")
        ),
        Json::Number(n) if n.is_f64() => {
            let text = n.to_string();
            if text.contains(['.', 'e', 'E']) {
                text
            } else {
                format!("{text}.0")
            }
        }
        other => other.to_string(),
    }
}

/// `text` as `# ` comment lines of at most 92 characters.
fn comment(out: &mut String, text: &str) {
    let mut line = String::from("#");
    for word in text.split_whitespace() {
        if line.len() + word.len() + 1 > 92 && line.len() > 1 {
            out.push_str(&line);
            out.push('\n');
            line = String::from("#");
        }
        line.push(' ');
        line.push_str(word);
    }
    if line.len() > 1 {
        out.push_str(&line);
        out.push('\n');
    }
}

/// The keys of one table: each with its comment, `key = value` (commented when `commented`
/// or when it has no value).
fn keys(out: &mut String, root: &Json, props: &[(String, Json)], values: &Json, commented: bool) {
    for (key, prop) in props {
        if key == "kind" {
            continue;
        }
        comment(out, &description(root, prop));
        match values.get(key) {
            Some(v) if !commented => {
                let _ = writeln!(out, "{key} = {}", toml_text(v));
            }
            Some(v) => {
                let _ = writeln!(out, "# {key} = {}", toml_text(v));
            }
            None => {
                let _ = writeln!(out, "# {key} =");
            }
        }
    }
}

/// Example values of the kinds a template shows commented (the defaults of each kind; the
/// `half_car` preset's parameters for a `vehicle` unit).
fn examples(table: &str) -> Vec<Json> {
    use crate::bridges::{Bridge, BridgeKind};
    let json = |v: Result<Json, serde_json::Error>| v.unwrap_or(Json::Null);
    match table {
        "bridge" => [BridgeKind::Plate, BridgeKind::Fe, BridgeKind::Beam]
            .map(|k| json(serde_json::to_value(Bridge::default().as_kind(k))))
            .to_vec(),
        "vehicle" => crate::Vehicle::examples()
            .into_iter()
            .map(|v| json(serde_json::to_value(v)))
            .collect(),
        _ => Vec::new(),
    }
}

/// The study file of the embedded defaults: every key with its meaning, unit and range as
/// comments (the types' doc comments), the keys of the other kinds commented.
/// `cosim study --config` of it runs the default study exactly.
pub fn write_defaults() -> String {
    let root = schema();
    let values = serde_json::to_value(StudyConfig::default()).unwrap_or(Json::Null);
    let mut out = String::from(
        "# A bridge-cosim study file: `cosim study --config FILE`. Every key is optional; these \
         are the\n# embedded defaults. Precedence: defaults < this file < --set KEY=VALUE < \
         the command line's\n# shortcuts. Lengths take a unit (112.5ft, 34.29m, 6.96in) or \
         are metres; other values SI.\n\n",
    );
    let props = properties(&root, &root);
    let (leaves, tables): (Vec<_>, Vec<_>) = props.into_iter().partition(|(_, p)| {
        // A table, or a table tagged by `kind`; an enum of plain values is a leaf.
        resolve(&root, p).get("properties").is_none() && variants(&root, p).is_empty()
    });
    keys(&mut out, &root, &leaves, &values, false);
    for (table, prop) in tables {
        let _ = writeln!(out, "\n[{table}]");
        comment(&mut out, &description(&root, &prop));
        let own = values.get(&table).cloned().unwrap_or(Json::Null);
        let kinds = variants(&root, &prop);
        if kinds.is_empty() {
            keys(&mut out, &root, &properties(&root, &prop), &own, false);
            continue;
        }
        let kind = own.get("kind").and_then(Json::as_str).unwrap_or_default();
        let names: Vec<String> = kinds.iter().map(|(k, _, _)| format!("{k:?}")).collect();
        comment(&mut out, &format!("kind: {}.", names.join(", ")));
        let _ = writeln!(out, "kind = {kind:?}");
        let mut shown: Vec<String> = Vec::new();
        let examples = examples(&table);
        for (name, text, schema) in &kinds {
            let props = properties(&root, schema);
            let example = examples
                .iter()
                .find(|e| e.get("kind").and_then(Json::as_str) == Some(name))
                .unwrap_or(&Json::Null);
            if name == kind {
                comment(&mut out, text);
                keys(&mut out, &root, &props, &own, false);
            } else {
                let own: Vec<&String> = props.iter().map(|(k, _)| k).collect();
                let kept: Vec<&str> = own
                    .iter()
                    .filter(|k| shown.contains(k) && **k != "kind")
                    .map(|k| k.as_str())
                    .collect();
                let _ = writeln!(out, "# --- kind = {name:?}: {text}");
                if !kept.is_empty() {
                    comment(&mut out, &format!("Its keys above: {}.", kept.join(", ")));
                }
                let fresh: Vec<_> = props
                    .into_iter()
                    .filter(|(k, _)| !shown.contains(k))
                    .collect();
                keys(&mut out, &root, &fresh, example, true);
                shown.extend(fresh.into_iter().map(|(k, _)| k));
                continue;
            }
            shown.extend(props.into_iter().map(|(k, _)| k));
        }
    }
    out
}

/// The docs' table of every key: key, kind, default and meaning, from the same schema.
pub fn keys_markdown() -> String {
    let root = schema();
    let values = serde_json::to_value(StudyConfig::default()).unwrap_or(Json::Null);
    let mut out =
        String::from("| key | kind | default (or example) | meaning |\n|---|---|---|---|\n");
    let mut row = |key: &str, kind: &str, value: Option<&Json>, text: &str| {
        let value = value.map_or(String::new(), |v| format!("`{}`", toml_text(v)));
        let _ = writeln!(
            out,
            "| `{key}` | {kind} | {value} | {} |",
            text.replace('|', "\\|")
        );
    };
    for (key, prop) in properties(&root, &root) {
        let s = resolve(&root, &prop);
        let kinds = variants(&root, &prop);
        if s.get("properties").is_some() {
            for (k, p) in properties(&root, &prop) {
                let v = values.get(&key).and_then(|t| t.get(&k));
                row(&format!("{key}.{k}"), "", v, &description(&root, &p));
            }
        } else if !kinds.is_empty() {
            let examples = examples(&key);
            let names: Vec<String> = kinds.iter().map(|(k, _, _)| format!("`{k}`")).collect();
            let v = values.get(&key).and_then(|t| t.get("kind"));
            row(&format!("{key}.kind"), "", v, &names.join(", "));
            for (name, _, schema) in &kinds {
                let example = examples
                    .iter()
                    .find(|e| e.get("kind").and_then(Json::as_str) == Some(name));
                for (k, p) in properties(&root, schema) {
                    if k != "kind" {
                        let v = example.and_then(|e| e.get(&k));
                        row(&format!("{key}.{k}"), name, v, &description(&root, &p));
                    }
                }
            }
        } else {
            row(&key, "", values.get(&key), &description(&root, &prop));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bridges::Bridge;

    #[test]
    fn a_study_file_is_a_regular_file_of_bounded_size() {
        let error = load(Some(Path::new("/dev/zero")), &[])
            .unwrap_err()
            .to_string();
        assert!(error.contains("not a regular file"), "{error}");
        let dir = tempfile::tempdir().unwrap();
        let big = dir.path().join("big.toml");
        std::fs::write(&big, vec![b'#'; (MAX_STUDY_FILE_BYTES + 1) as usize]).unwrap();
        let error = load(Some(&big), &[]).unwrap_err().to_string();
        assert!(error.contains("larger than the limit of 4MiB"), "{error}");
    }

    fn parse_text(text: &str, sets: &[&str]) -> Result<Loaded, FileError> {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("my.toml");
        std::fs::write(&path, text).unwrap();
        let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
        load(Some(&path), &sets).map_err(|e| match e {
            FileError::At { line, message, .. } => FileError::At {
                path: "my.toml".into(),
                line,
                message,
            },
            other => other,
        })
    }

    /// The error of `text` with `sets`, as shown.
    fn error(text: &str, sets: &[&str]) -> String {
        parse_text(text, sets).unwrap_err().to_string()
    }

    #[test]
    fn the_written_defaults_read_back_as_the_defaults() {
        let loaded = parse_text(&write_defaults(), &[]).unwrap();
        assert_eq!(loaded.config, StudyConfig::default());
    }

    #[test]
    fn every_commented_key_of_the_other_kinds_reads_too() {
        // Uncomment the keys of each other kind: each is a key of the schema.
        let text = write_defaults();
        let fe = text
            .replace("kind = \"plate\"", "kind = \"fe\"")
            .replace("modes_m = ", "# modes_m = ")
            .replace("modes_n = ", "# modes_n = ");
        let fe = uncomment_block(&fe, "# --- kind = \"fe\"");
        let loaded = parse_text(&fe, &[]).unwrap();
        assert_eq!(
            loaded.config.bridge,
            Bridge::default().as_kind(crate::BridgeKind::Fe)
        );
        loaded.config.validate().unwrap();
        let unit = text
            .replace("kind = \"hs20\"", "kind = \"vehicle\"")
            .replace("tire_damping = 0.0", "")
            .replace("coupling = \"pivot\"", "")
            .replace("friction_law = \"elasto-plastic\"", "");
        let unit = uncomment_block(&unit, "# --- kind = \"vehicle\"");
        let loaded = parse_text(&unit, &[]).unwrap();
        let model = loaded.config.vehicle.model().unwrap();
        let half = crate::Vehicle::named("half_car").unwrap().model().unwrap();
        assert_eq!(model.loads, half.loads);
        assert_eq!(model.parameters, half.parameters);
    }

    /// Uncomment the `# key = value` lines after the line starting with `marker`, up to the
    /// next marker or table.
    fn uncomment_block(text: &str, marker: &str) -> String {
        let mut on = false;
        text.lines()
            .map(|l| {
                if l.starts_with(marker) {
                    on = true;
                } else if l.starts_with("# ---") || l.starts_with('[') {
                    on = false;
                }
                match l.strip_prefix("# ") {
                    Some(rest) if on && rest.contains(" = ") && !rest.starts_with("---") => {
                        rest.to_owned()
                    }
                    _ => l.to_owned(),
                }
            })
            .collect::<Vec<_>>()
            .join("\n")
    }

    #[test]
    fn an_unknown_key_is_named_with_its_line() {
        let e = error(
            "speeds = [40]\n\n[bridge]\nkind = \"plate\"\nspam = 3\n",
            &[],
        );
        assert!(e.starts_with("my.toml:5: unknown key bridge.spam"), "{e}");
        let e = error("sped = [40]\n", &[]);
        assert!(e.starts_with("my.toml:1: unknown key sped"), "{e}");
        // A key of another kind is refused by the types.
        let e = error("[bridge]\nkind = \"plate\"\nei = 1e9\n", &[]);
        assert!(e.starts_with("my.toml:3: unknown key bridge.ei"), "{e}");
    }

    #[test]
    fn wrong_types_name_their_line() {
        let e = error("step = \"fast\"\n", &[]);
        assert!(e.starts_with("my.toml:1:"), "{e}");
        let e = error("[road]\nspacing = \"3 furlongs\"\n", &[]);
        assert!(
            e.starts_with("my.toml:2:") && e.contains("not a length"),
            "{e}"
        );
    }

    #[test]
    fn a_bad_value_is_located_in_the_file_unless_set_replaced_it() {
        let loaded = parse_text(
            "[bridge]\nkind = \"beam\"\nspan = \"30m\"\nzeta = 1.5\n",
            &[],
        )
        .unwrap();
        let e = loaded.config.validate().unwrap_err();
        let at = loaded.locate(&e).expect("from the file").to_string();
        assert!(
            at.ends_with("my.toml:4: bridge.zeta = 1.5: must be in [0, 1)"),
            "{at}"
        );
        let shortcut = parse_text(
            "[bridge]\nkind = \"beam\"\nspan = \"30m\"\nzeta = 1.5\n",
            &["bridge={kind=\"beam\", zeta=1.5}"],
        )
        .unwrap();
        assert!(shortcut.locate(&e).is_none(), "the table was replaced");
        let set = parse_text(
            "[bridge]\nkind = \"beam\"\nzeta = 0.5\n",
            &["bridge.zeta=1.5"],
        )
        .unwrap();
        let e = set.config.validate().unwrap_err();
        assert!(set.locate(&e).is_none(), "the value came from --set");
        assert!(e.to_string().starts_with("bridge.zeta = 1.5"), "{e}");
    }

    #[test]
    fn set_takes_toml_values_and_bare_words() {
        let loaded = parse_text(
            "",
            &[
                "road.realizations=1",
                "speeds=[60, 70]",
                "bridge.kind=fe",
                "bridge.nx=40",
            ],
        )
        .unwrap();
        assert_eq!(loaded.config.road.realizations, 1);
        assert_eq!(loaded.config.speeds_mph, [60.0, 70.0]);
        let Bridge::Fe(fe) = &loaded.config.bridge else {
            panic!("{:?}", loaded.config.bridge)
        };
        assert_eq!(fe.nx, 40);
        let e = error("", &["road.spam=1"]);
        assert!(e.contains("unknown field `spam`"), "{e}");
        let e = error("", &["novalue"]);
        assert!(e.contains("KEY=VALUE"), "{e}");
    }

    #[test]
    fn lengths_take_units_and_bare_numbers_are_metres() {
        let loaded = parse_text(
            "[bridge]\nkind = \"plate\"\nspan = \"100ft\"\nwidth = 12\n[road]\napproach = \"20m\"\n",
            &[],
        )
        .unwrap();
        let deck = loaded.config.bridge.plate().unwrap();
        assert_eq!(deck.a, 100.0 * 0.3048);
        assert_eq!(deck.x_mon, 50.0 * 0.3048);
        assert_eq!(deck.b, 12.0);
        assert_eq!(loaded.config.road.approach, 20.0);
    }

    #[test]
    fn several_vehicles_read_and_their_errors_name_the_entry() {
        let two = "[[vehicles]]\nkind = \"hs20\"\nlateral_offset = \"6ft\"\n\n[[vehicles]]\n\
                   preset = \"half_car\"\nkind = \"vehicle\"\nlateral_offset = -1.8\nx0 = \"-10m\"\n";
        let loaded = parse_text(two, &[]).unwrap();
        loaded.config.validate().unwrap();
        let group = loaded.config.group().unwrap();
        assert_eq!(group.members.len(), 2);
        assert_eq!(group.members[1].0.x0, -10.0);
        assert_eq!(group.loads().forces.len(), 10);
        // The same through --set, as a TOML array of inline tables.
        let set = parse_text(
            "",
            &[
                "vehicles=[{kind=\"hs20\", lateral_offset=\"6ft\"}, {kind=\"vehicle\", \
               preset=\"half_car\", lateral_offset=-1.8, x0=\"-10m\"}]",
            ],
        )
        .unwrap();
        assert_eq!(set.config, loaded.config);
        let refused = |text: &str| error(text, &[]);
        let e = refused("[[vehicles]]\nkind = \"hs20\"\nspam = 1\n");
        assert!(e.starts_with("my.toml:") && e.contains("spam"), "{e}");
        let invalid = |text: &str| {
            let loaded = parse_text(text, &[]).unwrap();
            loaded.config.validate().unwrap_err().to_string()
        };
        let e = invalid(&format!("{two}k_susp = [1.0]\n"));
        assert!(e.starts_with("vehicles[2].k_susp = [1.0]"), "{e}");
        let e = invalid(&two.replace("lateral_offset = -1.8", "lateral_offset = 6"));
        assert!(e.contains("vehicles[2].lateral_offset"), "{e}");
        let e = invalid(&format!("lateral_offset = 1.0\n{two}"));
        assert!(e.contains("not both"), "{e}");
        let five = "[[vehicles]]\nkind = \"vehicle\"\npreset = \"class9\"\n".repeat(5);
        let e = invalid(&five);
        assert!(e.contains("50 wheels; the deck takes 40"), "{e}");
    }

    #[test]
    fn the_docs_table_is_the_schemas() {
        let table = keys_markdown();
        let docs =
            std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/study.md"))
                .unwrap_or_default();
        if std::env::var_os("BLESS").is_some() {
            println!("{table}");
        }
        assert!(
            docs.contains(&table),
            "docs/study.md does not hold the generated key table (BLESS=1 prints it):\n{table}"
        );
    }
}
