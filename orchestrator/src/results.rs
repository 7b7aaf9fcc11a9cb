//! Streamed CSV results, easy to compare with fmpy's.
//!
//! Format: a header `time,component.variable,…`, then one row per recorded communication
//! point. Reals are written as the shortest decimal text that reads back to the same f64
//! (ryu: `0.25`, `1.0`, `1e-7`, `NaN`, `inf`; Python's `float()` and numpy read all of them),
//! integers as integers, booleans as 0/1, Strings as text (quoted when they hold a comma or a
//! quote, quotes doubled, as RFC 4180 asks; an empty String is `""`). A String's line breaks
//! and backslashes are written as the escapes `\n`, `\r` and `\\`, so that every line of the
//! file is one whole row: no String an FMU returns can start a line, and none can forge the
//! `# INCOMPLETE` marker below. A run
//! that fails keeps every row computed before the failure, followed by one last line
//!
//! ```text
//! # INCOMPLETE: <reason> at t = <time>
//! ```
//!
//! A reader that skips `#` comment lines (pandas `comment='#'`, numpy `comments='#'`) reads
//! the partial results; a complete file has no such line.
//!
//! The file only ever holds whole rows. Rows are gathered in memory and written in whole-row
//! chunks (64 KiB), each followed by a reserve of [`RESERVE`] bytes: a comment line that
//! says the run has not finished. The disk space for the marker is therefore always taken
//! before any row that could need it. When a write fails (the disk is full, the file size
//! limit is reached), the file is cut back to the last whole row and the marker is written
//! over the reserve, which needs no new space; a run killed outright (SIGKILL) leaves the
//! reserve line itself as its marker. A complete run cuts the reserve off.

use std::fs::File;
use std::io::{Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

use fmi2_schema::DataType;

use crate::master::{RecordError, Recorder};

/// Bytes kept on disk after the last whole row for the `# INCOMPLETE` marker.
pub const RESERVE: usize = 512;

/// The reserve line: what a file whose writer never closed it says.
const UNFINISHED: &str = "# INCOMPLETE: the run did not finish writing this file";

/// Rows are written to the file in chunks of about this many bytes.
const CHUNK: usize = 1 << 16;

/// What [`CsvRecorder`] writes to: a file it can cut back (a `File`; tests use a disk of
/// their own).
pub trait ResultsFile: Write + Seek {
    /// Cut the file to `length` bytes (as [`File::set_len`]).
    fn set_len(&mut self, length: u64) -> std::io::Result<()>;
}

impl ResultsFile for File {
    fn set_len(&mut self, length: u64) -> std::io::Result<()> {
        File::set_len(self, length)
    }
}

/// Writes rows to a CSV file as the run goes.
#[derive(Debug)]
pub struct CsvRecorder<F: ResultsFile = File> {
    path: PathBuf,
    file: F,
    /// Whole rows not yet in the file.
    pending: Vec<u8>,
    /// Bytes of whole rows (and the header) in the file, before the reserve.
    committed: u64,
    /// Time of the last row in the file, and of the last row gathered.
    committed_time: Option<f64>,
    pending_time: Option<f64>,
    types: Vec<DataType>,
    texts: Vec<String>,
    /// Rows gathered (written or pending), and rows in the file.
    rows: u64,
    committed_rows: u64,
    /// The file is closed: complete, or marked.
    closed: bool,
}

impl CsvRecorder<File> {
    /// Create (or truncate) the file at `path`.
    pub fn create(path: &Path) -> std::io::Result<Self> {
        Ok(Self::new(File::create(path)?, path))
    }
}

impl<F: ResultsFile> CsvRecorder<F> {
    /// Write to `file`, an empty file called `path` in messages.
    pub fn new(file: F, path: &Path) -> Self {
        Self {
            path: path.to_owned(),
            file,
            pending: Vec::with_capacity(CHUNK + RESERVE + 1024),
            committed: 0,
            committed_time: None,
            pending_time: None,
            types: Vec::new(),
            texts: Vec::new(),
            rows: 0,
            committed_rows: 0,
            closed: false,
        }
    }

    /// The file being written.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Rows recorded so far (after a failed write: the rows that made it into the file).
    pub fn rows(&self) -> u64 {
        self.rows
    }

    fn failed(&self, cause: std::io::Error) -> RecordError {
        RecordError::Write {
            path: self.path.clone(),
            cause,
        }
    }
}

/// A CSV field on one line: line breaks and backslashes escaped (`\n`, `\r`, `\\`), then
/// quoted when it holds a comma or a quote. Column names go through it too, so neither a
/// variable name nor a String value can start a line of the file.
fn field(name: &str) -> String {
    let one_line = if name.contains(['\n', '\r', '\\']) {
        name.replace('\\', "\\\\")
            .replace('\n', "\\n")
            .replace('\r', "\\r")
    } else {
        name.to_owned()
    };
    if one_line.contains([',', '"']) {
        format!("\"{}\"", one_line.replace('"', "\"\""))
    } else {
        one_line
    }
}

/// Write a String field; empty as `""` so that it is not read as a missing value. Line
/// breaks become `\n` / `\r` (and `\` becomes `\\`, so the escape reads back unambiguously):
/// a field never spans lines, so a line of the file never starts inside a String.
fn write_text(out: &mut impl Write, text: &str) -> std::io::Result<()> {
    if text.is_empty() {
        return out.write_all(b"\"\"");
    }
    out.write_all(field(text).as_bytes())
}

/// Write a Real as shortest round-trip text (ryu: `0.1`, `1.0`, `1e-7`, `NaN`, `inf`).
pub fn write_real(out: &mut impl Write, value: f64) -> std::io::Result<()> {
    let mut buffer = ryu::Buffer::new();
    out.write_all(buffer.format(value).as_bytes())
}

/// Write an integer.
fn write_integer(out: &mut impl Write, value: i64) -> std::io::Result<()> {
    // i64 has at most 20 characters with sign.
    let mut digits = [0u8; 20];
    let mut n = value.unsigned_abs();
    let mut i = digits.len();
    loop {
        i -= 1;
        digits[i] = b'0' + (n % 10) as u8;
        n /= 10;
        if n == 0 {
            break;
        }
    }
    if value < 0 {
        out.write_all(b"-")?;
    }
    out.write_all(&digits[i..])
}

/// The reserve line, [`RESERVE`] bytes.
fn reserve_line() -> Vec<u8> {
    let mut line = UNFINISHED.as_bytes().to_vec();
    line.resize(RESERVE - 1, b' ');
    line.push(b'\n');
    line
}

/// The marker line, cut to fit in the reserve.
fn marker_line(reason: &str, time: f64) -> Vec<u8> {
    let mut reason = reason.replace(['\n', '\r'], " ");
    // "# INCOMPLETE: " + " at t = " + a time of at most 24 characters + "\n" + "…".
    let room = RESERVE - 14 - 8 - 24 - 1 - 3;
    if reason.len() > room {
        let mut cut = room;
        while !reason.is_char_boundary(cut) {
            cut -= 1;
        }
        reason.truncate(cut);
        reason.push('…');
    }
    let mut line = format!("# INCOMPLETE: {reason} at t = ").into_bytes();
    // Infallible: writing to a Vec.
    let _ = write_real(&mut line, time);
    line.push(b'\n');
    line
}

impl<F: ResultsFile> CsvRecorder<F> {
    fn write_start(&mut self, columns: &[String], types: &[DataType]) -> std::io::Result<()> {
        self.types = types.to_vec();
        let strings = types.iter().filter(|t| **t == DataType::String).count();
        self.texts = vec![String::new(); strings];
        self.pending.extend_from_slice(b"time");
        for column in columns {
            write!(self.pending, ",{}", field(column))?;
        }
        self.pending.push(b'\n');
        self.write_pending()
    }

    fn write_row(&mut self, time: f64, values: &[f64]) -> std::io::Result<()> {
        let out = &mut self.pending;
        write_real(out, time)?;
        let mut texts = self.texts.iter();
        for (value, data_type) in values.iter().zip(&self.types) {
            out.push(b',');
            match data_type {
                DataType::Integer | DataType::Boolean => write_integer(out, *value as i64)?,
                DataType::String => write_text(out, texts.next().map_or("", |t| t))?,
                DataType::Real => write_real(out, *value)?,
            }
        }
        out.push(b'\n');
        self.rows += 1;
        self.pending_time = Some(time);
        // A system call per chunk, not per row.
        if self.pending.len() >= CHUNK {
            self.write_pending()?;
        }
        Ok(())
    }

    /// Write the pending whole rows, then the reserve, over the old reserve. On failure the
    /// file is cut back to its last whole row and marked.
    fn write_pending(&mut self) -> std::io::Result<()> {
        let rows = self.pending.len() as u64;
        self.pending.extend_from_slice(&reserve_line());
        let written = self
            .file
            .seek(SeekFrom::Start(self.committed))
            .and_then(|_| self.file.write_all(&self.pending))
            .and_then(|()| self.file.flush());
        self.pending.clear();
        match written {
            Ok(()) => {
                self.committed += rows;
                self.committed_time = self.pending_time.or(self.committed_time);
                self.committed_rows = self.rows;
                Ok(())
            }
            Err(cause) => {
                self.rows = self.committed_rows;
                let time = self.committed_time.unwrap_or(f64::NAN);
                // The marker goes where the reserve was; if even that fails the file still
                // ends with whole rows and the reserve line.
                let _ = self.close_with(&marker_line(&format!("writing failed: {cause}"), time));
                Err(cause)
            }
        }
    }

    /// Cut the file after its whole rows and end it with `tail` (a marker, or nothing).
    fn close_with(&mut self, tail: &[u8]) -> std::io::Result<()> {
        self.closed = true;
        let end = self.committed + tail.len() as u64;
        let written = self
            .file
            .seek(SeekFrom::Start(self.committed))
            .and_then(|_| self.file.write_all(tail))
            .and_then(|()| self.file.set_len(end))
            .and_then(|()| self.file.flush());
        if written.is_err() {
            // No part of a marker: whole rows only.
            let _ = self.file.set_len(self.committed);
        }
        written
    }

    fn write_incomplete(&mut self, reason: &str, time: f64) -> std::io::Result<()> {
        if self.closed {
            // Already marked (a failed write marks the file itself).
            return Ok(());
        }
        if !self.pending.is_empty() {
            self.write_pending()?;
        }
        self.close_with(&marker_line(reason, time))
    }

    fn write_finish(&mut self) -> std::io::Result<()> {
        if self.closed {
            return Ok(());
        }
        if !self.pending.is_empty() {
            self.write_pending()?;
        }
        self.close_with(b"")
    }
}

impl<F: ResultsFile> Recorder for CsvRecorder<F> {
    fn start(&mut self, columns: &[String], types: &[DataType]) -> Result<(), RecordError> {
        self.write_start(columns, types)
            .map_err(|cause| self.failed(cause))
    }

    fn row(&mut self, time: f64, values: &[f64]) -> Result<(), RecordError> {
        self.write_row(time, values)
            .map_err(|cause| self.failed(cause))
    }

    fn texts(&mut self, values: &[String]) -> Result<(), RecordError> {
        self.texts.resize(values.len(), String::new());
        for (kept, value) in self.texts.iter_mut().zip(values) {
            kept.clone_from(value);
        }
        Ok(())
    }

    fn incomplete(&mut self, reason: &str, time: f64) -> Result<(), RecordError> {
        self.write_incomplete(reason, time)
            .map_err(|cause| self.failed(cause))
    }

    fn finish(&mut self) -> Result<(), RecordError> {
        self.write_finish().map_err(|cause| self.failed(cause))
    }
}

impl<F: ResultsFile> Drop for CsvRecorder<F> {
    /// Neither finished nor marked: the rows gathered go to the file, which keeps the reserve
    /// line as its marker.
    fn drop(&mut self) {
        if !self.closed && !self.pending.is_empty() {
            let _ = self.write_pending();
        }
    }
}

#[cfg(test)]
mod tests {
    use std::cell::RefCell;
    use std::io::{Seek, SeekFrom, Write};
    use std::path::Path;
    use std::rc::Rc;

    use fmi2_schema::DataType;

    use super::{CsvRecorder, RESERVE, ResultsFile, write_integer, write_real, write_text};
    use crate::master::Recorder;

    /// A disk with `free` bytes left: a file grows only while there is room (a write that
    /// does not fit writes what fits, then fails as ENOSPC does), overwriting costs nothing.
    #[derive(Default)]
    struct Disk {
        data: Vec<u8>,
        free: usize,
    }

    struct DiskFile {
        disk: Rc<RefCell<Disk>>,
        position: usize,
    }

    impl Write for DiskFile {
        fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
            let mut disk = self.disk.borrow_mut();
            let room = disk.data.len().saturating_sub(self.position) + disk.free;
            let n = buf.len().min(room);
            if n == 0 && !buf.is_empty() {
                return Err(std::io::ErrorKind::StorageFull.into());
            }
            let end = self.position + n;
            if end > disk.data.len() {
                disk.free -= end - disk.data.len();
                disk.data.resize(end, 0);
            }
            disk.data[self.position..end].copy_from_slice(&buf[..n]);
            self.position = end;
            Ok(n)
        }

        fn flush(&mut self) -> std::io::Result<()> {
            Ok(())
        }
    }

    impl Seek for DiskFile {
        fn seek(&mut self, to: SeekFrom) -> std::io::Result<u64> {
            let SeekFrom::Start(position) = to else {
                unimplemented!("the recorder seeks from the start")
            };
            self.position = position as usize;
            Ok(position)
        }
    }

    impl ResultsFile for DiskFile {
        fn set_len(&mut self, length: u64) -> std::io::Result<()> {
            let mut disk = self.disk.borrow_mut();
            let length = length as usize;
            if length > disk.data.len() + disk.free {
                return Err(std::io::ErrorKind::StorageFull.into());
            }
            disk.free = disk.free + disk.data.len() - length;
            disk.data.resize(length, 0);
            Ok(())
        }
    }

    /// Record `rows` rows as the master does (stop at the first error) on a disk with `free`
    /// bytes; the file's text and whether the run completed.
    fn record_on(free: usize, rows: usize) -> (String, bool) {
        let disk = Rc::new(RefCell::new(Disk {
            free,
            ..Disk::default()
        }));
        let file = DiskFile {
            disk: Rc::clone(&disk),
            position: 0,
        };
        let mut csv = CsvRecorder::new(file, Path::new("out.csv"));
        let columns = ["a.x".to_owned(), "a.n".to_owned()];
        let mut complete = csv
            .start(&columns, &[DataType::Real, DataType::Integer])
            .is_ok();
        for k in 0..rows {
            if !complete {
                break;
            }
            complete = csv
                .row(k as f64 * 0.125, &[1.0 / (k + 3) as f64, k as f64])
                .is_ok();
        }
        complete = complete && csv.finish().is_ok();
        drop(csv);
        let text = String::from_utf8(disk.borrow().data.clone()).unwrap();
        (text, complete)
    }

    #[test]
    fn a_full_disk_leaves_whole_rows_and_the_marker() {
        let rows = 20_000;
        let (full, complete) = record_on(usize::MAX / 2, rows);
        assert!(
            complete && !full.contains('#'),
            "{}",
            &full[full.len() - 200..]
        );
        let expected: Vec<&str> = full.lines().collect();
        assert_eq!(expected.len(), rows + 1);
        // From no room at all to room for nearly everything, in uneven steps.
        let mut marked = 0;
        let tiny = (0..2 * RESERVE).step_by(13);
        for free in tiny.chain((0..full.len() + RESERVE).step_by(7919)) {
            let (text, complete) = record_on(free, rows);
            if text.is_empty() {
                assert!(
                    !complete && free < 2 * RESERVE,
                    "free {free}: nothing written"
                );
                continue;
            }
            let lines: Vec<&str> = text.lines().collect();
            if complete {
                assert_eq!(text, full, "free {free}");
                continue;
            }
            assert!(text.ends_with('\n'), "free {free}: the last line is whole");
            let (last, before) = lines.split_last().expect("at least the marker");
            assert!(
                last.starts_with("# INCOMPLETE: writing failed: ") && last.contains("at t = "),
                "free {free}: {last}"
            );
            assert_eq!(
                before,
                &expected[..before.len()],
                "free {free}: whole rows only"
            );
            // The marker's time is the last row's.
            if let Some(row) = before.get(1..).and_then(|rows| rows.last()) {
                let time = row.split(',').next().unwrap();
                assert!(
                    last.ends_with(&format!("at t = {time}")),
                    "{last} after {row}"
                );
            }
            assert!(text.len() <= free, "free {free}: the file fits");
            marked += 1;
        }
        assert!(marked > 50, "{marked} runs hit the full disk");
    }

    #[test]
    fn the_marker_fits_in_the_reserve() {
        let line = super::marker_line(&"é".repeat(4 * RESERVE), -1.234_567_890_123_456_7e-300);
        assert!(line.len() <= RESERVE, "{}", line.len());
        assert!(String::from_utf8(line).unwrap().ends_with("e-300\n"));
        assert_eq!(super::reserve_line().len(), RESERVE);
    }

    #[test]
    fn a_file_never_closed_ends_with_the_reserve_line_as_its_marker() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("out.csv");
        let mut csv = CsvRecorder::create(&path).unwrap();
        csv.start(&["a.x".to_owned()], &[DataType::Real]).unwrap();
        csv.row(0.0, &[1.5]).unwrap();
        drop(csv);
        let text = std::fs::read_to_string(&path).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines[..2], ["time,a.x", "0.0,1.5"]);
        assert!(
            lines[2].starts_with("# INCOMPLETE: the run did not finish"),
            "{text}"
        );
        assert_eq!(lines.len(), 3);
    }

    #[test]
    fn strings_are_quoted_as_csv_requires() {
        for (text, written) in [
            ("plain", "plain"),
            ("", "\"\""),
            ("a,b", "\"a,b\""),
            ("say \"hi\"", "\"say \"\"hi\"\"\""),
            ("two\nlines", "two\\nlines"),
            ("x\n# INCOMPLETE: forged", "x\\n# INCOMPLETE: forged"),
            ("crlf\r\n,", "\"crlf\\r\\n,\""),
            ("back\\slash\n", "back\\\\slash\\n"),
        ] {
            let mut out = Vec::new();
            write_text(&mut out, text).unwrap();
            let out = String::from_utf8(out).unwrap();
            assert_eq!(out, written);
            assert!(!out.contains(['\n', '\r']), "{out:?} spans lines");
        }
    }

    #[test]
    fn reals_round_trip() {
        for value in [
            0.0,
            1.0,
            -2.5,
            0.1,
            1e-7,
            123456.789,
            1e300,
            -3.0e-310,
            f64::MIN_POSITIVE,
        ] {
            let mut out = Vec::new();
            write_real(&mut out, value).unwrap();
            let text = String::from_utf8(out).unwrap();
            assert_eq!(text.parse::<f64>().unwrap(), value, "{text}");
        }
    }

    #[test]
    fn integers() {
        for value in [0i64, 7, -7, 2147483647, -2147483648] {
            let mut out = Vec::new();
            write_integer(&mut out, value).unwrap();
            assert_eq!(String::from_utf8(out).unwrap(), value.to_string());
        }
    }
}
