//! Tacview ACMI 2.2 text files (`--acmi`): a replay of the aircraft's positions and attitudes
//! that Tacview opens, with events (weapon-envelope entries).
//!
//! ```text
//! FileType=text/acmi/tacview                       header, then global properties (object 0)
//! FileVersion=2.2
//! 0,ReferenceTime=2000-01-01T00:00:00Z
//! 0,ReferenceLongitude=0
//! 0,ReferenceLatitude=0
//! 0,Title=…
//! 0,DataSource=Skyward
//! #0                                               a frame: seconds after ReferenceTime
//! 101,T=0|0|6096|0|0|0,Name=F-4E,Color=Blue,Type=Air+FixedWing,Coalition=Allies
//! 0,Event=Message|101|W1 envelope entered          an event (global object 0)
//! ```
//!
//! `T=` is longitude | latitude | altitude | roll | pitch | yaw: degrees (longitude and
//! latitude as offsets from the reference point), metres above sea level, degrees. The flat
//! earth of a simulation (x north, y east, m) is placed on the sphere around the reference
//! point by the local tangent-plane approximation `Δlat = x/R`, `Δlon = y/(R cos lat₀)`
//! (R = 6,371,000 m), exact enough for an engagement a few tens of kilometres across. The
//! object's name, colour and type are written with its first position only (ACMI keeps
//! properties until they change). Rows are buffered; as with the CSV writer, what was
//! written stays in the file when a run fails.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use super::output_error;
use crate::error::CliError;

/// Mean earth radius of the tangent-plane placement, m.
pub const EARTH_RADIUS_M: f64 = 6_371_000.0;

/// A replayed object: its ACMI id (hexadecimal in the file, > 0) and static properties.
#[derive(Debug, Clone, PartialEq)]
pub struct AcmiObject {
    /// Object id (written in hexadecimal).
    pub id: u64,
    /// `Name=` (e.g. the aircraft identifier).
    pub name: String,
    /// `Color=`: Tacview's colours (`Red`, `Blue`, …).
    pub color: &'static str,
    /// `Type=` tags, e.g. `Air+FixedWing`.
    pub kind: &'static str,
    /// `Coalition=`: the side Tacview groups the object with (e.g. `Allies`, `Enemies`).
    pub coalition: &'static str,
}

/// One object's state in a frame: flat-earth position and attitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AcmiState {
    /// North of the reference point, m.
    pub north_m: f64,
    /// East of the reference point, m.
    pub east_m: f64,
    /// Altitude, m.
    pub altitude_m: f64,
    /// Roll, deg.
    pub roll_deg: f64,
    /// Pitch, deg.
    pub pitch_deg: f64,
    /// Yaw (heading), deg.
    pub yaw_deg: f64,
}

/// The file's global properties.
#[derive(Debug, Clone, PartialEq)]
pub struct AcmiHeader {
    /// `Title=`.
    pub title: String,
    /// `ReferenceTime=` (ISO 8601 UTC), the time of frame `#0`.
    pub reference_time: String,
    /// Reference latitude, deg.
    pub reference_latitude_deg: f64,
    /// Reference longitude, deg.
    pub reference_longitude_deg: f64,
}

/// An ACMI 2.2 file being written frame by frame.
pub struct AcmiWriter<W: Write = BufWriter<File>> {
    out: W,
    path: PathBuf,
    cos_lat0: f64,
    objects: Vec<AcmiObject>,
    introduced: Vec<bool>,
    line: String,
}

impl AcmiWriter<BufWriter<File>> {
    /// Create (truncate) `path` and write the header.
    pub fn create(
        path: &Path,
        header: &AcmiHeader,
        objects: Vec<AcmiObject>,
    ) -> Result<Self, CliError> {
        let file = File::create(path).map_err(|e| output_error(path, e))?;
        Self::from_writer(BufWriter::new(file), path, header, objects)
    }
}

impl<W: Write> AcmiWriter<W> {
    /// Write to any `Write`; `path` names it in errors.
    pub fn from_writer(
        out: W,
        path: &Path,
        header: &AcmiHeader,
        objects: Vec<AcmiObject>,
    ) -> Result<Self, CliError> {
        let mut w = AcmiWriter {
            out,
            path: path.to_path_buf(),
            cos_lat0: header.reference_latitude_deg.to_radians().cos(),
            introduced: vec![false; objects.len()],
            objects,
            line: String::new(),
        };
        let text = format!(
            "FileType=text/acmi/tacview\nFileVersion=2.2\n0,ReferenceTime={}\n0,ReferenceLongitude={}\n0,ReferenceLatitude={}\n0,Title={}\n0,DataSource=Skyward\n",
            header.reference_time,
            header.reference_longitude_deg,
            header.reference_latitude_deg,
            escape(&header.title)
        );
        w.write(&text)?;
        Ok(w)
    }

    fn write(&mut self, text: &str) -> Result<(), CliError> {
        self.out
            .write_all(text.as_bytes())
            .map_err(|e| output_error(&self.path, e))
    }

    /// One frame at `t_s` seconds after the reference time: `states[i]` of `objects[i]`.
    pub fn frame(&mut self, t_s: f64, states: &[AcmiState]) -> Result<(), CliError> {
        use std::fmt::Write as _;
        self.line.clear();
        let _ = writeln!(self.line, "#{}", trim(t_s, 4));
        for (i, s) in states.iter().enumerate().take(self.objects.len()) {
            let o = &self.objects[i];
            let dlat = (s.north_m / EARTH_RADIUS_M).to_degrees();
            let dlon = (s.east_m / (EARTH_RADIUS_M * self.cos_lat0)).to_degrees();
            let _ = write!(
                self.line,
                "{:x},T={}|{}|{}|{}|{}|{}",
                o.id,
                trim(dlon, 7),
                trim(dlat, 7),
                trim(s.altitude_m, 1),
                trim(s.roll_deg, 1),
                trim(s.pitch_deg, 1),
                trim(s.yaw_deg, 1)
            );
            if !self.introduced[i] {
                self.introduced[i] = true;
                let _ = write!(
                    self.line,
                    ",Name={},Color={},Type={},Coalition={}",
                    escape(&o.name),
                    o.color,
                    o.kind,
                    escape(o.coalition)
                );
            }
            self.line.push('\n');
        }
        let line = std::mem::take(&mut self.line);
        let r = self.write(&line);
        self.line = line;
        r
    }

    /// An event in the current frame: `Event=Message|id|text` (Tacview shows it on the
    /// timeline and by the object).
    pub fn message(&mut self, id: u64, text: &str) -> Result<(), CliError> {
        let line = format!("0,Event=Message|{id:x}|{}\n", escape(text));
        self.write(&line)
    }

    /// Flush buffered frames, reporting any error.
    pub fn flush(&mut self) -> Result<(), CliError> {
        self.out.flush().map_err(|e| output_error(&self.path, e))
    }

    /// Flush and return the inner writer.
    pub fn finish(mut self) -> Result<W, CliError> {
        self.flush()?;
        Ok(self.out)
    }
}

/// `value` with at most `decimals` decimals, trailing zeros trimmed, never `-0`.
fn trim(value: f64, decimals: usize) -> String {
    let text = skyward_data::format::fixed(value, decimals);
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        text
    }
}

/// ACMI text values escape `,` and line breaks with a backslash.
fn escape(text: &str) -> String {
    text.replace('\\', "\\\\")
        .replace(',', "\\,")
        .replace('\n', "\\\n")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn header_frames_and_events_follow_acmi_2_2() {
        let header = AcmiHeader {
            title: "A vs B, neutral".into(),
            reference_time: "2000-01-01T00:00:00Z".into(),
            reference_latitude_deg: 60.0,
            reference_longitude_deg: 10.0,
        };
        let objects = vec![
            AcmiObject {
                id: 0x101,
                name: "F-4E".into(),
                color: "Blue",
                kind: "Air+FixedWing",
                coalition: "Allies",
            },
            AcmiObject {
                id: 0x102,
                name: "GENF".into(),
                color: "Red",
                kind: "Air+FixedWing",
                coalition: "Enemies",
            },
        ];
        let mut w =
            AcmiWriter::from_writer(Vec::new(), Path::new("m.acmi"), &header, objects).unwrap();
        // 1 km north is 1000/R rad of latitude = 0.0089932°; 1 km east at 60°N is twice the
        // degrees of longitude (cos 60° = 0.5): 0.0179864°.
        let s = |n, e| AcmiState {
            north_m: n,
            east_m: e,
            altitude_m: 6096.0,
            roll_deg: -0.0,
            pitch_deg: 2.5,
            yaw_deg: 90.0,
        };
        w.frame(0.0, &[s(0.0, 0.0), s(1000.0, 1000.0)]).unwrap();
        w.frame(0.0625, &[s(10.0, 0.0), s(1000.0, 990.0)]).unwrap();
        w.message(0x101, "W1 envelope entered").unwrap();
        let text = String::from_utf8(w.finish().unwrap()).unwrap();
        assert_eq!(
            text,
            "FileType=text/acmi/tacview
FileVersion=2.2
0,ReferenceTime=2000-01-01T00:00:00Z
0,ReferenceLongitude=10
0,ReferenceLatitude=60
0,Title=A vs B\\, neutral
0,DataSource=Skyward
#0
101,T=0|0|6096|0|2.5|90,Name=F-4E,Color=Blue,Type=Air+FixedWing,Coalition=Allies
102,T=0.0179864|0.0089932|6096|0|2.5|90,Name=GENF,Color=Red,Type=Air+FixedWing,Coalition=Enemies
#0.0625
101,T=0|0.0000899|6096|0|2.5|90
102,T=0.0178066|0.0089932|6096|0|2.5|90
0,Event=Message|101|W1 envelope entered
"
        );
    }
}
