//! Task files for hybrid impedance control: the pre-programmed task file and the configuration
//! of Patel & Shadpey (2005, §5.2.1–5.2.2) in one TOML file. A `[config]` section gives the
//! environment, the tool frame and the constraint frame; each `[[segment]]` gives the pose to
//! reach at its end, the hybrid selection, the desired impedance and the desired force for the
//! 6 degrees of freedom.
//!
//! ```toml
//! [config]
//! tool_frame = "tip"                   # frame of the robot model that carries the tool
//!
//! [config.constraint_frame]
//! kind = "world"                       # "world": fixed; "tool": moves with the tool frame
//! rotation = [0.0, 0.0, 0.0]           # rpy of R_WC ("world") or R_TC ("tool"), rad
//!
//! [config.environment]                 # optional: absent = free space
//! position = [0.0, 0.0, 1.0]           # origin of the surface frame (world, m)
//! rotation = [0.0, 0.0, 0.0]           # rpy of the surface frame; its z = outward normal
//! stiffness = 1.0e4                    # N/m, >= 0 (0 = no compliant surface)
//! damping = 50.0                       # N s/m, >= 0
//!
//! [[segment]]
//! duration = 2.0                       # s, > 0
//! position = [1.5, 0.0, 1.0]           # target tool position at the end (world, m)
//! orientation = [1.5708, -1.5708, 0.0] # target tool rpy at the end (world, rad)
//! selection = { translation = ["p", "p", "f"], rotation = ["p", "p", "p"] }
//! mass = [1.0, 1.0, 1.0, 0.1, 0.1, 0.1]           # each > 0
//! damping = [80.0, 80.0, 80.0, 5.0, 5.0, 5.0]     # each > 0
//! stiffness = [1600.0, 1600.0, 1600.0, 60.0, 60.0, 60.0]  # each > 0
//! force = [0.0, 0.0, -20.0, 0.0, 0.0, 0.0]        # desired wrench, 0 on position axes
//! ```
//!
//! Conventions:
//! - Every rotation is roll–pitch–yaw in radians as in URDF: `R = Rz(yaw) Ry(pitch) Rx(roll)`
//!   about fixed axes (`nalgebra::UnitQuaternion::from_euler_angles(roll, pitch, yaw)`).
//! - The six entries of `selection`, `mass`, `damping`, `stiffness` and `force` are per axis of
//!   the constraint frame {C}: translations x, y, z, then rotations about x, y, z. `"p"` is
//!   position (impedance) control, `"f"` force control ([`AxisSelection`]). The impedance is
//!   diagonal in {C}.
//! - `force` is the wrench `[f; m]` (N, N·m) that the tool is to exert ON the environment, in
//!   {C} axes: with the surface normal pointing out of the surface, pressing on it is a
//!   negative normal force. Entries on position-controlled axes must be 0.
//! - There is no start pose in the file: the first segment starts at the robot's pose when the
//!   task starts ([`TaskFile::trajectory`]), so one file serves from any reachable start.
//!   Segment k runs from `t_k = Σ durations[..k]` to `t_{k+1}` with t = 0 at the start; before
//!   0 the first segment and after the end the last segment is active (its target held).
//!
//! Every error is a [`ControlError::TaskFile`] with the file, the line and the field: TOML
//! syntax, unknown keys, missing fields, wrong types or array lengths, non-finite numbers,
//! non-positive durations and impedances, negative environment stiffness or damping, unknown
//! selection letters or constraint-frame kinds, no segment, a force-controlled axis without a
//! compliant environment (no `[config.environment]` or stiffness 0; reported at the
//! segment's `selection`), a non-zero desired force on a position-controlled axis, and (in
//! [`TaskFile::tool_frame_id`]) a tool frame the model does not have.

use std::path::Path;

use crate::Impedance;
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3, Vector6};
use serde::Deserialize;
use tether_constrained::{AxisControl, AxisSelection, ConstraintFrame, HybridTask};
use tether_rbd::{FrameId, JointKind, Model};
use toml::{Spanned, Value};

use crate::cartesian_trajectory::CartesianQuintic;
use crate::compliant::SpringDamperSurface;
use crate::ControlError;

/// The `[config]` section.
#[derive(Debug, Clone, PartialEq)]
pub struct TaskConfig {
    /// Name of the tool frame in the robot model.
    pub tool_frame: String,
    /// The constraint frame {C}.
    pub constraint_frame: ConstraintFrame,
    /// The compliant surface (`None` in free space).
    pub environment: Option<SpringDamperSurface>,
}

/// One `[[segment]]`.
#[derive(Debug, Clone, PartialEq)]
pub struct TaskSegment {
    /// Duration (s, > 0).
    pub duration: f64,
    /// The tool pose to reach at the end of the segment (world).
    pub target: Isometry3<f64>,
    /// Force or position control per axis of {C}.
    pub selection: AxisSelection,
    /// The desired impedance.
    pub impedance: Impedance,
    /// The desired wrench on the environment in {C} axes (zero on position axes).
    pub force: Vector6<f64>,
    /// The line of the segment's `[[segment]]` header (or first key).
    pub line: usize,
    /// The line of the segment's `position`.
    pub position_line: usize,
}

/// A parsed task file (module documentation).
#[derive(Debug, Clone, PartialEq)]
pub struct TaskFile {
    /// The configuration.
    pub config: TaskConfig,
    /// The segments, in file order (at least one).
    pub segments: Vec<TaskSegment>,
    source: String,
    tool_frame_line: usize,
}

/// The world origin of the first joint of the chain to `frame` and a bound on the distance of
/// the frame from it (see [`TaskFile::check_reach`]); `None` with a free-flyer or an unbounded
/// prismatic joint.
fn reach_bound(model: &Model, frame: FrameId) -> Option<(Vector3<f64>, f64)> {
    let f = model.frame(frame);
    let mut reach = f.body_from_frame.translation.vector.norm();
    let mut body = f.body;
    let mut origin = None;
    while body.0 != 0 {
        let parent = model.parent(body);
        let joint = model.parent_from_joint(body).translation.vector;
        match model.joint_kind(body) {
            JointKind::FreeFlyer => return None,
            JointKind::Prismatic { .. } => {
                let p = model.joint_properties(body);
                let travel = p.lower.abs().max(p.upper.abs());
                if !travel.is_finite() {
                    return None;
                }
                reach += travel;
            }
            JointKind::Revolute { .. } => {}
        }
        if parent.0 == 0 {
            origin = Some(joint);
        } else {
            reach += joint.norm();
        }
        body = parent;
    }
    origin.map(|o| (o, reach))
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFile {
    config: RawConfig,
    segment: Option<Vec<Spanned<RawSegment>>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, expecting = "a table [config]")]
struct RawConfig {
    tool_frame: Spanned<Value>,
    constraint_frame: RawConstraintFrame,
    environment: Option<RawEnvironment>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, expecting = "a table with `kind` and `rotation`")]
struct RawConstraintFrame {
    kind: Spanned<Value>,
    rotation: Spanned<Value>,
}

#[derive(Deserialize)]
#[serde(
    deny_unknown_fields,
    expecting = "a table with `position`, `rotation`, `stiffness` and `damping`"
)]
struct RawEnvironment {
    position: Spanned<Value>,
    rotation: Spanned<Value>,
    stiffness: Spanned<Value>,
    damping: Spanned<Value>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, expecting = "a [[segment]] table")]
struct RawSegment {
    duration: Spanned<Value>,
    position: Spanned<Value>,
    orientation: Spanned<Value>,
    selection: Spanned<RawSelection>,
    mass: Spanned<Value>,
    damping: Spanned<Value>,
    stiffness: Spanned<Value>,
    force: Spanned<Value>,
}

#[derive(Deserialize)]
#[serde(
    deny_unknown_fields,
    expecting = "a table { translation = [3 letters], rotation = [3 letters] }"
)]
struct RawSelection {
    translation: Spanned<Value>,
    rotation: Spanned<Value>,
}

/// Builds errors with the file name and the line of a byte offset.
struct Reporter<'a> {
    source: &'a str,
    text: &'a str,
}

impl Reporter<'_> {
    fn line(&self, offset: usize) -> usize {
        1 + self.text[..offset.min(self.text.len())]
            .bytes()
            .filter(|&b| b == b'\n')
            .count()
    }

    fn error(&self, offset: usize, field: &str, message: impl Into<String>) -> ControlError {
        ControlError::TaskFile {
            file: self.source.to_string(),
            line: self.line(offset),
            field: field.to_string(),
            message: message.into(),
        }
    }

    /// The key whose value starts at or before `offset` on its line (`key = value`, also
    /// inside inline tables; the last key of a table header), for the errors of serde that do
    /// not name their field.
    fn key_before(&self, offset: usize) -> String {
        let offset = offset.min(self.text.len());
        let line_start = self.text[..offset].rfind('\n').map_or(0, |i| i + 1);
        let head = &self.text[line_start..offset];
        let Some(eq) = head.rfind('=') else {
            // A table header: its last key.
            let line = self.text[line_start..].lines().next().unwrap_or("").trim();
            if let Some(name) = line.strip_prefix('[') {
                let name = name.trim_start_matches('[');
                let name = &name[..name.find(']').unwrap_or(name.len())];
                return name.rsplit('.').next().unwrap_or("").trim().to_string();
            }
            return String::new();
        };
        let key = head[..eq].rsplit(['{', ',']).next().unwrap_or("");
        key.trim().trim_matches('"').to_string()
    }

    fn number(&self, value: &Spanned<Value>, field: &str) -> Result<f64, ControlError> {
        let x = match value.get_ref() {
            Value::Float(x) => *x,
            Value::Integer(i) => *i as f64,
            other => {
                return Err(self.error(
                    value.span().start,
                    field,
                    format!("expected a number, found {}", other.type_str()),
                ))
            }
        };
        if x.is_finite() {
            Ok(x)
        } else {
            Err(self.error(value.span().start, field, format!("is not finite ({x})")))
        }
    }

    fn array<const N: usize>(
        &self,
        value: &Spanned<Value>,
        field: &str,
    ) -> Result<[f64; N], ControlError> {
        let bad = |what: String| self.error(value.span().start, field, what);
        let Value::Array(items) = value.get_ref() else {
            return Err(bad(format!(
                "expected an array of {N} numbers, found {}",
                value.get_ref().type_str()
            )));
        };
        if items.len() != N {
            return Err(bad(format!(
                "expected an array of {N} numbers, found {} entries",
                items.len()
            )));
        }
        let mut out = [0.0; N];
        for (k, item) in items.iter().enumerate() {
            out[k] = match item {
                Value::Float(x) => *x,
                Value::Integer(i) => *i as f64,
                other => {
                    return Err(bad(format!(
                        "entry {k}: expected a number, found {}",
                        other.type_str()
                    )))
                }
            };
            if !out[k].is_finite() {
                return Err(bad(format!("entry {k} is not finite ({})", out[k])));
            }
        }
        Ok(out)
    }

    fn positive6(&self, value: &Spanned<Value>, field: &str) -> Result<Vector6<f64>, ControlError> {
        let x = self.array::<6>(value, field)?;
        if let Some(k) = x.iter().position(|&v| v <= 0.0) {
            return Err(self.error(
                value.span().start,
                field,
                format!("entry {k} must be > 0, found {}", x[k]),
            ));
        }
        Ok(Vector6::from(x))
    }

    fn rotation(
        &self,
        value: &Spanned<Value>,
        field: &str,
    ) -> Result<UnitQuaternion<f64>, ControlError> {
        let [r, p, y] = self.array::<3>(value, field)?;
        Ok(UnitQuaternion::from_euler_angles(r, p, y))
    }

    fn string(&self, value: &Spanned<Value>, field: &str) -> Result<String, ControlError> {
        match value.get_ref() {
            Value::String(s) if !s.is_empty() => Ok(s.clone()),
            Value::String(_) => Err(self.error(value.span().start, field, "must not be empty")),
            other => Err(self.error(
                value.span().start,
                field,
                format!("expected a string, found {}", other.type_str()),
            )),
        }
    }

    fn selection(
        &self,
        value: &Spanned<Value>,
        field: &str,
    ) -> Result<[AxisControl; 3], ControlError> {
        let bad = |what: String| self.error(value.span().start, field, what);
        let Value::Array(items) = value.get_ref() else {
            return Err(bad(format!(
                "expected an array of 3 letters \"p\" or \"f\", found {}",
                value.get_ref().type_str()
            )));
        };
        if items.len() != 3 {
            return Err(bad(format!(
                "expected an array of 3 letters \"p\" or \"f\", found {} entries",
                items.len()
            )));
        }
        let mut out = [AxisControl::Position; 3];
        for (k, item) in items.iter().enumerate() {
            out[k] = match item {
                Value::String(s) if s == "p" => AxisControl::Position,
                Value::String(s) if s == "f" => AxisControl::Force,
                Value::String(s) => {
                    return Err(bad(format!(
                        "entry {k}: unknown selection `{s}` (\"p\" position, \"f\" force)"
                    )))
                }
                other => {
                    return Err(bad(format!(
                        "entry {k}: expected \"p\" or \"f\", found {}",
                        other.type_str()
                    )))
                }
            };
        }
        Ok(out)
    }
}

const AXES: [&str; 6] = [
    "along x", "along y", "along z", "about x", "about y", "about z",
];

impl TaskFile {
    /// Reads and parses the task file at `path`.
    ///
    /// # Errors
    /// [`ControlError::TaskFile`] (line 0 when the file cannot be read), as [`Self::parse`].
    pub fn read(path: impl AsRef<Path>) -> Result<Self, ControlError> {
        let path = path.as_ref();
        let source = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| ControlError::TaskFile {
            file: source.clone(),
            line: 0,
            field: String::new(),
            message: e.to_string(),
        })?;
        Self::parse_named(&text, &source)
    }

    /// Parses task-file TOML `text` (errors name the source `"<string>"`).
    ///
    /// # Errors
    /// [`ControlError::TaskFile`] naming the line and field (module documentation).
    pub fn parse(text: &str) -> Result<Self, ControlError> {
        Self::parse_named(text, "<string>")
    }

    fn parse_named(text: &str, source: &str) -> Result<Self, ControlError> {
        let report = Reporter { source, text };
        let raw: RawFile = toml::from_str(text).map_err(|e| {
            let offset = e.span().map_or(0, |s| s.start);
            // serde names the field in backticks ("unknown field `x`", "missing field `x`");
            // type and syntax errors do not, then the key in front of the value is the field.
            let message = e.message();
            let named =
                message.starts_with("unknown field") || message.starts_with("missing field");
            let field = match message.split('`').nth(1) {
                Some(f) if named => f.to_string(),
                _ => report.key_before(offset),
            };
            report.error(offset, &field, e.message().trim())
        })?;
        let c = raw.config;
        let tool_frame = report.string(&c.tool_frame, "tool_frame")?;
        let rotation = report.rotation(&c.constraint_frame.rotation, "rotation")?;
        let constraint_frame = match report.string(&c.constraint_frame.kind, "kind")?.as_str() {
            "world" => ConstraintFrame::World(rotation),
            "tool" => ConstraintFrame::Tool(rotation),
            other => {
                return Err(report.error(
                    c.constraint_frame.kind.span().start,
                    "kind",
                    format!("unknown constraint frame kind `{other}` (world, tool)"),
                ))
            }
        };
        let environment = match &c.environment {
            None => None,
            Some(env) => {
                let position = Vector3::from(report.array::<3>(&env.position, "position")?);
                let rotation = report.rotation(&env.rotation, "rotation")?;
                let mut values = [0.0; 2];
                for (k, (value, field)) in
                    [(&env.stiffness, "stiffness"), (&env.damping, "damping")]
                        .into_iter()
                        .enumerate()
                {
                    values[k] = report.number(value, field)?;
                    if values[k] < 0.0 {
                        return Err(report.error(
                            value.span().start,
                            field,
                            format!("must be >= 0, found {}", values[k]),
                        ));
                    }
                }
                Some(SpringDamperSurface {
                    world_from_surface: Isometry3::from_parts(
                        Translation3::from(position),
                        rotation,
                    ),
                    stiffness: values[0],
                    damping: values[1],
                })
            }
        };
        let compliant = environment.as_ref().is_some_and(|e| e.stiffness > 0.0);
        let raw_segments = raw.segment.unwrap_or_default();
        if raw_segments.is_empty() {
            return Err(report.error(
                text.trim_end().len(),
                "segment",
                "the task needs at least one [[segment]]",
            ));
        }
        let mut segments = Vec::with_capacity(raw_segments.len());
        for (index, entry) in raw_segments.into_iter().enumerate() {
            let line = report.line(entry.span().start);
            let s = entry.into_inner();
            let duration = report.number(&s.duration, "duration")?;
            if duration <= 0.0 {
                return Err(report.error(
                    s.duration.span().start,
                    "duration",
                    format!("segment {index}: must be > 0, found {duration}"),
                ));
            }
            let position = Vector3::from(report.array::<3>(&s.position, "position")?);
            let orientation = report.rotation(&s.orientation, "orientation")?;
            let sel = s.selection.get_ref();
            let selection = AxisSelection {
                translation: report.selection(&sel.translation, "translation")?,
                rotation: report.selection(&sel.rotation, "rotation")?,
            };
            let impedance = Impedance {
                mass: report.positive6(&s.mass, "mass")?,
                damping: report.positive6(&s.damping, "damping")?,
                stiffness: report.positive6(&s.stiffness, "stiffness")?,
            };
            let force = Vector6::from(report.array::<6>(&s.force, "force")?);
            let flags = selection.force_flags();
            if let Some(k) = flags.iter().position(|&f| f) {
                if !compliant {
                    return Err(report.error(
                        s.selection.span().start,
                        "selection",
                        format!(
                            "segment {index}: force control {} but the environment has no \
                             stiffness (no [config.environment] or stiffness 0)",
                            AXES[k]
                        ),
                    ));
                }
            }
            if let Some(k) = (0..6).find(|&k| !flags[k] && force[k] != 0.0) {
                return Err(report.error(
                    s.force.span().start,
                    "force",
                    format!(
                        "segment {index}: desired force {} is {} on a position-controlled axis \
                         (must be 0)",
                        AXES[k], force[k]
                    ),
                ));
            }
            segments.push(TaskSegment {
                duration,
                target: Isometry3::from_parts(Translation3::from(position), orientation),
                selection,
                impedance,
                force,
                line,
                position_line: report.line(s.position.span().start),
            });
        }
        Ok(Self {
            config: TaskConfig {
                tool_frame,
                constraint_frame,
                environment,
            },
            segments,
            source: source.to_string(),
            tool_frame_line: report.line(c.tool_frame.span().start),
        })
    }

    /// The total duration (s).
    pub fn duration(&self) -> f64 {
        self.segments.iter().map(|s| s.duration).sum()
    }

    /// The Cartesian quintic from `start` (the tool pose when the task starts, t = 0) through
    /// the segments' targets.
    ///
    /// # Errors
    /// `NonFinite` for a non-finite start pose.
    pub fn trajectory(&self, start: &Isometry3<f64>) -> Result<CartesianQuintic, ControlError> {
        let mut poses = Vec::with_capacity(self.segments.len() + 1);
        poses.push(*start);
        poses.extend(self.segments.iter().map(|s| s.target));
        let durations: Vec<f64> = self.segments.iter().map(|s| s.duration).collect();
        CartesianQuintic::through(0.0, &poses, &durations)
    }

    /// Index of the segment active at `t` (segment k on `[t_k, t_{k+1})`; the first before
    /// 0, the last from its start on).
    pub fn segment_index_at(&self, t: f64) -> usize {
        let mut end = 0.0;
        for (k, s) in self.segments.iter().enumerate() {
            end += s.duration;
            if t < end {
                return k;
            }
        }
        self.segments.len() - 1
    }

    /// The segment active at `t` ([`Self::segment_index_at`]).
    pub fn segment_at(&self, t: f64) -> &TaskSegment {
        &self.segments[self.segment_index_at(t)]
    }

    /// The selection active at `t`.
    pub fn selection_at(&self, t: f64) -> AxisSelection {
        self.segment_at(t).selection
    }

    /// The desired impedance active at `t`.
    pub fn impedance_at(&self, t: f64) -> Impedance {
        self.segment_at(t).impedance
    }

    /// The desired wrench (constraint-frame axes) active at `t`.
    pub fn force_at(&self, t: f64) -> Vector6<f64> {
        self.segment_at(t).force
    }

    /// The hybrid task (constraint frame and selection) active at `t`.
    pub fn hybrid_task_at(&self, t: f64) -> HybridTask {
        HybridTask::new(self.config.constraint_frame, self.selection_at(t))
    }

    /// Checks every target position against a bound on the reach of the tool frame in `model`:
    /// the distance from the first joint's origin (fixed in the world) is at most the sum of
    /// the joint offsets down the chain, the tool frame's offset and, for prismatic joints,
    /// their largest travel. A target beyond it cannot be reached (the arm would stretch
    /// through its singularity towards it); targets inside may still be unreachable. Chains
    /// with a free-flyer are not checked. [`crate::AhicController::from_task_file`] calls it.
    ///
    /// # Errors
    /// [`Self::tool_frame_id`]; [`ControlError::TaskFile`] at the `position` of the first
    /// segment whose target is beyond the bound.
    pub fn check_reach(&self, model: &Model) -> Result<(), ControlError> {
        let frame = self.tool_frame_id(model)?;
        let Some((origin, reach)) = reach_bound(model, frame) else {
            return Ok(());
        };
        for (k, s) in self.segments.iter().enumerate() {
            let distance = (s.target.translation.vector - origin).norm();
            if distance > reach {
                return Err(ControlError::TaskFile {
                    file: self.source.clone(),
                    line: s.position_line,
                    field: "position".to_string(),
                    message: format!(
                        "segment {k}: the target is {distance:.4} m from the first joint of \
                         `{}`, beyond the reach bound {reach:.4} m of model `{}`",
                        self.config.tool_frame,
                        model.name()
                    ),
                });
            }
        }
        Ok(())
    }

    /// The id of the tool frame in `model`.
    ///
    /// # Errors
    /// [`ControlError::TaskFile`] with the line of `tool_frame` when the model has no such
    /// frame.
    pub fn tool_frame_id(&self, model: &Model) -> Result<FrameId, ControlError> {
        model
            .frame_id(&self.config.tool_frame)
            .map_err(|_| ControlError::TaskFile {
                file: self.source.clone(),
                line: self.tool_frame_line,
                field: "tool_frame".to_string(),
                message: format!(
                    "`{}` is not a frame of model `{}`",
                    self.config.tool_frame,
                    model.name()
                ),
            })
    }
}
