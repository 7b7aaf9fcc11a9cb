//! The study's recorder: reduces each case while it runs and keeps a decimated history of
//! the few cases that are plotted; and [`Stoppable`], any recorder that a stop request
//! (a cancelled study, a signal to `cosim run`) ends between two rows.

use fmi2_schema::DataType;
use orchestrator::master::{RecordError, Recorder};

use crate::analysis::CaseMetrics;
use crate::plan::CasePlan;
use crate::results::Trace;

/// The recorded column of axle `axle`'s (from 0) left tire force, `truck.F_tire[2·axle + 1]`.
pub fn left_tire(axle: usize) -> String {
    format!("truck.F_tire[{}]", 2 * axle + 1)
}

/// Interval of the rows kept of a plotted history (s): a plot's resolution, whatever the
/// communication step.
const TRACE_INTERVAL: f64 = 0.005;

/// Rows between kept history rows at communication step `step` (at least 1).
fn trace_every(step: f64) -> usize {
    ((TRACE_INTERVAL / step).round() as usize).max(1)
}

/// Feeds [`CaseMetrics`]; optionally keeps a [`Trace`].
pub struct StudyRecorder<'p> {
    plan: &'p CasePlan,
    deck_span: f64,
    /// The case's reduction, from the first row on.
    pub metrics: Option<CaseMetrics>,
    /// The kept history, if asked for and the columns allow it.
    pub trace: Option<Trace>,
    /// Columns of the traced first-axle position, deflection and left tire of each axle.
    trace_columns: Option<(usize, usize, Vec<usize>)>,
    /// Column of the monitor section's moment, when the deck records it.
    moment_column: Option<usize>,
}

impl<'p> StudyRecorder<'p> {
    /// A recorder for the case `plan` on a deck of span `deck_span` (m).
    pub fn new(plan: &'p CasePlan, deck_span: f64, keep_trace: bool) -> Self {
        let trace = keep_trace.then(|| Trace {
            case: plan.name.clone(),
            coupling: plan.coupling.unwrap_or(crate::Coupling::OneWay),
            speed_mph: plan.speed_mph,
            time: Vec::new(),
            front_position: Vec::new(),
            deflection: Vec::new(),
            tire: Vec::new(),
            moment: Vec::new(),
        });
        Self {
            plan,
            deck_span,
            metrics: None,
            trace,
            trace_columns: None,
            moment_column: None,
        }
    }
}

impl Recorder for StudyRecorder<'_> {
    fn start(&mut self, columns: &[String], _types: &[DataType]) -> Result<(), RecordError> {
        let metrics = CaseMetrics::new(self.plan, columns, self.deck_span)
            .map_err(|e| RecordError::Refused(Box::new(e)))?;
        self.metrics = Some(metrics);
        let at = |name: &str| columns.iter().position(|c| c == name);
        let wheels = columns
            .iter()
            .filter(|c| c.starts_with("truck.F_tire["))
            .count();
        let tires: Option<Vec<usize>> = (0..wheels / 2).map(|axle| at(&left_tire(axle))).collect();
        if let (Some(x), Some(w), Some(tires)) = (at("truck.x[1]"), at("bridge.w_mon"), tires) {
            if let Some(trace) = self.trace.as_mut() {
                trace.tire = vec![Vec::new(); tires.len()];
            }
            self.trace_columns = Some((x, w, tires));
            self.moment_column = at("bridge.M_mon");
        } else {
            self.trace = None;
        }
        Ok(())
    }

    fn row(&mut self, time: f64, values: &[f64]) -> Result<(), RecordError> {
        let Some(metrics) = self.metrics.as_mut() else {
            return Ok(());
        };
        metrics.observe(time, values);
        if let (Some(trace), Some((x, w, tires))) = (self.trace.as_mut(), &self.trace_columns)
            && (metrics.rows - 1) % trace_every(self.plan.step) == 0
        {
            trace.time.push(time);
            trace.front_position.push(values[*x]);
            trace.deflection.push(values[*w]);
            for (history, &c) in trace.tire.iter_mut().zip(tires) {
                history.push(values[c]);
            }
            if let Some(m) = self.moment_column {
                trace.moment.push(values[m]);
            }
        }
        Ok(())
    }

    fn incomplete(&mut self, _reason: &str, _time: f64) -> Result<(), RecordError> {
        // The master returns the run's error; nothing of a failed case is kept.
        Ok(())
    }

    fn finish(&mut self) -> Result<(), RecordError> {
        Ok(())
    }
}

/// A recorder that refuses the next row once `stop` gives a reason, which ends the run
/// through the master's ordinary error path (instances freed, temporary folders removed).
pub struct Stoppable<'a, R: Recorder> {
    inner: &'a mut R,
    stop: &'a dyn Fn() -> Option<String>,
    /// Time of the last row written.
    pub last_time: Option<f64>,
    /// Why the run was stopped.
    pub stopped: Option<String>,
}

impl<'a, R: Recorder> Stoppable<'a, R> {
    /// `inner`, stopped when `stop` says why.
    pub fn new(inner: &'a mut R, stop: &'a dyn Fn() -> Option<String>) -> Self {
        Self {
            inner,
            stop,
            last_time: None,
            stopped: None,
        }
    }

    /// After a stopped run: mark the results with why and the last row's time.
    ///
    /// # Errors
    /// The inner recorder's.
    pub fn mark_stopped(&mut self) -> Result<(), RecordError> {
        match &self.stopped {
            Some(reason) => self
                .inner
                .incomplete(reason, self.last_time.unwrap_or(f64::NAN)),
            None => Ok(()),
        }
    }
}

impl<R: Recorder> Recorder for Stoppable<'_, R> {
    fn start(&mut self, columns: &[String], types: &[DataType]) -> Result<(), RecordError> {
        self.inner.start(columns, types)
    }

    fn row(&mut self, time: f64, values: &[f64]) -> Result<(), RecordError> {
        if let Some(reason) = (self.stop)() {
            self.stopped = Some(reason.clone());
            return Err(RecordError::Refused(reason.into()));
        }
        self.inner.row(time, values)?;
        self.last_time = Some(time);
        Ok(())
    }

    // Forwarded explicitly: the trait's default would drop String columns' text.
    fn texts(&mut self, values: &[String]) -> Result<(), RecordError> {
        self.inner.texts(values)
    }

    fn incomplete(&mut self, reason: &str, time: f64) -> Result<(), RecordError> {
        self.inner.incomplete(reason, time)
    }

    fn finish(&mut self) -> Result<(), RecordError> {
        self.inner.finish()
    }
}
