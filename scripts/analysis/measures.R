# Reading the measures of a study: an experiment's trials.csv
# (docs/experiments.md) or any CSV with subject, condition, optionally trial,
# then measures (docs/report.md "Input").

kIdColumns <- c("subject", "design", "order", "condition", "phase", "trial")
# thesis L531-542: the main tests use the evaluation trials; the practice
# game (no assistance) and the post-evaluation are other phases
kMainPhase <- "evaluation"
# the thesis's order of the conditions (Tables 3.2-3.10, Figures 3.10-3.24);
# the table task's (chapter 4) after them; others in order of appearance
kConditionOrder <- c("NG", "EC", "RE", "VHC", "CRA", "WPRA", "DPRA")

# the thesis's tables and figures: which measures each groups (docs/report.md)
thesis_groups <- function(design) {
  if (identical(design, "exp1")) {
    return(list(
      list(title = "Task performance", table = c("", ""), figure = "3.10",
           measures = c("completion_time_s", "path_deviation_u2", "path_length_u", "itae_u_s2")),
      list(title = "Energy on the HIP-NIP spring", table = c("", ""),
           figure = "3.11", measures = c("spring_energy_N_u_s"))))
  }
  if (identical(design, "exp2")) {
    return(list(
      list(title = "Task performance", table = c("3.1", "3.2"), figure = "3.20",
           measures = c("completion_time_s", "faults")),
      # energies and works "normalized with respect to task completion
      # time" (L552): each trial's total over its completion time
      list(title = "Consumed energy", table = c("3.3", "3.4"), figure = "3.21(a)",
           measures = c("e_h_per_s_N_u_per_s", "e_c_per_s_N_u_per_s", "e_total_per_s_N_u_per_s")),
      list(title = "Work done on the ball", table = c("3.5", "3.6"), figure = "3.21(b)",
           measures = c("w_h_per_s_N_u_per_s", "w_c_per_s_N_u_per_s", "w_total_per_s_N_u_per_s")),
      list(title = "Efficiency", table = c("3.7", "3.8"), figure = "3.24",
           measures = c("eta_h", "eta_c", "eta_total"))))
  }
  list()
}

# a unit from a measure's name (docs/measures.md: the unit is the suffix)
kUnitSuffixes <- c(
  "_N_u_per_s" = "N u/s", "_N_u_s" = "N u s", "_N_u" = "N u", "_u_s2" = "u s^2",
  "_u_s" = "u s", "_u2" = "u^2", "_N_s" = "N s", "_N" = "N", "_u" = "u", "_s" = "s")
kMeasureNames <- c(
  completion_time_s = "Completion time", faults = "Faults", e_h_N_u = "E_H", e_c_N_u = "E_C",
  e_total_N_u = "E_Total", w_h_N_u = "W_H", w_c_N_u = "W_C", w_total_N_u = "W_Total",
  e_h_per_s_N_u_per_s = "E_H", e_c_per_s_N_u_per_s = "E_C", e_total_per_s_N_u_per_s = "E_Total",
  w_h_per_s_N_u_per_s = "W_H", w_c_per_s_N_u_per_s = "W_C", w_total_per_s_N_u_per_s = "W_Total",
  eta_h = "eta_H", eta_c = "eta_C", eta_total = "eta_Total", path_deviation_u2 = "Path deviation",
  path_length_u = "Path length", itae_u_s2 = "ITAE", spring_energy_N_u_s = "W (HIP-NIP spring)",
  role_exchanges = "Role exchanges")

measure_unit <- function(name) {
  for (suffix in names(kUnitSuffixes)) {
    if (endsWith(name, suffix)) return(unname(kUnitSuffixes[suffix]))
  }
  ""
}

measure_label <- function(name) {
  base <- if (name %in% names(kMeasureNames)) kMeasureNames[[name]] else name
  unit <- measure_unit(name)
  if (nzchar(unit)) paste0(base, " (", unit, ")") else base
}

order_conditions <- function(found) {
  c(intersect(kConditionOrder, found), setdiff(found, kConditionOrder))
}

single_design <- function(d, path) {
  if (!("design" %in% names(d))) return("")
  designs <- unique(d$design)
  if (length(designs) > 1) {
    i <- match(designs[2], d$design)
    fail_input(path, attr(d, "lines")[i], column_label("design", match("design", names(d))),
               paste("a second design", quoted(designs[2]), "in one study"))
  }
  designs[1]
}

# E_Total = E_H + E_C (docs/measures.md; thesis Table 3.3), per trial, as
# totals and over the completion time
add_derived <- function(values) {
  if (all(c("e_h_N_u", "e_c_N_u") %in% names(values)) && !("e_total_N_u" %in% names(values))) {
    values$e_total_N_u <- values$e_h_N_u + values$e_c_N_u
  }
  per_s <- c("e_h_per_s_N_u_per_s", "e_c_per_s_N_u_per_s")
  if (all(per_s %in% names(values)) && !("e_total_per_s_N_u_per_s" %in% names(values))) {
    values$e_total_per_s_N_u_per_s <- values$e_h_per_s_N_u_per_s + values$e_c_per_s_N_u_per_s
  }
  values
}

choose_measures <- function(wanted, available, design, path) {
  if (identical(wanted, "all")) return(available)
  if (length(wanted) == 0) {
    grouped <- unlist(lapply(thesis_groups(design), `[[`, "measures"))
    chosen <- intersect(grouped, available)
    return(if (length(chosen) > 0) chosen else available)
  }
  unknown <- setdiff(wanted, available)
  if (length(unknown) > 0) {
    fail_input("", 0, "--measures", paste0("no measure ", quoted(unknown[1]), " in ", path))
  }
  wanted
}

check_unique_cells <- function(d, path, has_trial) {
  key <- paste(d$subject, d$condition, if (has_trial) d$trial else "", sep = "\r")
  dup <- which(duplicated(key))
  if (length(dup) > 0) {
    what <- if (has_trial) "subject, condition and trial" else
      "subject and condition (without a trial column each row is one subject x condition)"
    fail_input(path, attr(d, "lines")[dup[1]], "", paste("a second row of the same", what))
  }
}

# the unit of the tests (docs/report.md "Cases"): "subject", each subject's
# trials averaged per condition; or "trial", each subject x trial number a
# case of its own, as the thesis's SPSS analysis took them (its error df)
kCases <- c("subject", "trial")

# the ids the tests take as cases: the subjects, or subject:trial
case_ids <- function(d, keep, cases, path) {
  if (cases == "subject") return(d$subject[keep])
  if (!("trial" %in% names(d))) {
    fail_input(path, 1, "--cases", "'trial' needs a trial column (the header has none)")
  }
  paste(d$subject[keep], d$trial[keep], sep = ":")
}

# the study: one long frame (subject, condition, measure, value) of the
# main phase's trials, where subject is the case the tests take (see
# kCases), the design, the conditions in the thesis's order
read_measures <- function(path, wanted, cases = "subject") {
  d <- read_csv_text(path)
  require_columns(d, path, c("subject", "condition"))
  nonempty_column(d, path, "subject")
  nonempty_column(d, path, "condition")
  design <- single_design(d, path)
  has_trial <- "trial" %in% names(d)
  if (has_trial) numeric_column(d, path, "trial", allow_missing = FALSE)
  measure_cols <- setdiff(names(d), kIdColumns)
  if (length(measure_cols) == 0) fail_input(path, 1, "", "no measure columns after the id columns")
  values <- lapply(stats::setNames(measure_cols, measure_cols), function(m) numeric_column(d, path, m))
  values <- add_derived(values)
  phase_note <- ""
  keep <- rep(TRUE, nrow(d))
  if ("phase" %in% names(d)) {
    keep <- d$phase == kMainPhase
    phase_note <- sprintf("%d of %d rows are of phase '%s' (the others, %s, are not in the tests)",
                          sum(keep), nrow(d), kMainPhase,
                          paste(setdiff(unique(d$phase), kMainPhase), collapse = ", "))
    if (!any(keep)) fail_input(path, 0, "phase", sprintf("no rows of phase '%s'", kMainPhase))
  }
  check_unique_cells(d[keep, ], path, has_trial)
  measures <- choose_measures(wanted, names(values), design, path)
  ids <- case_ids(d, keep, cases, path)
  long <- do.call(rbind, lapply(measures, function(m) {
    data.frame(subject = ids, condition = d$condition[keep], measure = m,
               value = values[[m]][keep])
  }))
  list(long = long, design = design, measures = measures, phase_note = phase_note,
       cases = cases, subjects = unique(d$subject[keep]),
       conditions = order_conditions(unique(d$condition[keep])), rows = nrow(d),
       trial = if (has_trial) d$trial[keep] else NULL, raw = d, values = values, keep = keep)
}
