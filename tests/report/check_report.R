# Checks a report's numbers against R's libraries called here directly
# (issue 14 §5). Usage:
#   Rscript check_report.R afex STUDY_DIR REPORT_DIR   exp2: ANOVA + pairwise
#   Rscript check_report.R afex-trials STUDY_DIR REPORT_DIR
#                         the same of a report made with --cases trial
#   Rscript check_report.R ttest STUDY_DIR REPORT_DIR  exp1: paired t-tests
# Exits 1 naming the first number that differs by more than 1e-6.

kTolerance <- 1e-6
suppressPackageStartupMessages({
  library(afex)
  library(emmeans)
})

args <- commandArgs(TRUE)
mode <- args[1]
study <- args[2]
report <- args[3]

fail <- function(...) {
  cat("check_report:", ..., "\n", file = stderr())
  quit(status = 1)
}

same <- function(what, got, want) {
  if (length(got) != length(want)) fail(what, ": ", length(got), " values, expected ", length(want))
  bad <- which(is.na(got) != is.na(want) | abs(got - want) > kTolerance * pmax(1, abs(want)))
  if (length(bad) > 0) fail(what, ": report ", got[bad[1]], ", direct ", want[bad[1]])
}

# the evaluation trials of trials.csv averaged per subject x condition, or
# with `by_trial` each subject x trial number as a case of its own, written
# here without the report's code
subject_means <- function(measure, by_trial = FALSE) {
  d <- read.csv(file.path(study, "trials.csv"))
  d <- d[d$phase == "evaluation", ]
  if (by_trial) d$subject <- paste(d$subject, d$trial, sep = ":")
  if (measure == "e_total_N_u") d$e_total_N_u <- d$e_h_N_u + d$e_c_N_u
  if (measure == "e_total_per_s_N_u_per_s") {
    d$e_total_per_s_N_u_per_s <- d$e_h_per_s_N_u_per_s + d$e_c_per_s_N_u_per_s
  }
  m <- aggregate(d[[measure]], by = list(subject = d$subject, condition = d$condition), FUN = mean)
  names(m)[3] <- "value"
  m
}

# the report's cells (after its outlier rule) for the tests with the rule
report_cells <- function(measure) {
  c <- read.csv(file.path(report, "tables", "cells.csv"))
  c[c$measure == measure, c("subject", "condition", "value")]
}

direct_anova <- function(cells, levels) {
  cells$subject <- factor(cells$subject)
  cells$condition <- factor(cells$condition, levels = levels)
  fit <- suppressMessages(aov_ez("subject", "value", cells, within = "condition"))
  s <- suppressWarnings(summary(fit))
  # a measure without spread (every cell equal, as the fault counts of a
  # small study after the outlier rule) has no Mauchly test
  sph <- s$sphericity.tests
  has_test <- !is.null(sph) && length(sph) > 0 && nrow(sph) > 0
  violated <- has_test && !is.na(sph[1, "p-value"]) && sph[1, "p-value"] < 0.05
  a <- suppressWarnings(anova(fit, es = "pes", correction = if (violated) "HF" else "none"))
  pw <- as.data.frame(summary(pairs(emmeans(fit, ~condition), adjust = "bonferroni")))
  list(a = a, pw = pw, w = if (has_test) sph[1, "Test statistic"] else NA_real_)
}

check_anova <- function(by_trial = FALSE) {
  anova <- read.csv(file.path(report, "tables", "anova.csv"))
  pairwise <- read.csv(file.path(report, "tables", "pairwise.csv"))
  levels <- c("EC", "RE", "VHC")
  for (rule in c(FALSE, TRUE)) {
    rows <- anova[anova$outlier_rule == rule, ]
    if (nrow(rows) < 11) fail("anova.csv has", nrow(rows), "rows with outlier_rule", rule)
    for (m in rows$measure) {
      cells <- if (rule) report_cells(m) else subject_means(m, by_trial)
      d <- direct_anova(cells, levels)
      r <- rows[rows$measure == m, ]
      what <- paste(m, "rule", rule)
      same(paste(what, "F"), r$F, d$a[1, "F"])
      same(paste(what, "df"), c(r$df, r$df_error), c(d$a[1, "num Df"], d$a[1, "den Df"]))
      same(paste(what, "p"), r$p, d$a[1, "Pr(>F)"])
      same(paste(what, "pes"), r$pes, d$a[1, "pes"])
      same(paste(what, "Mauchly W"), r$mauchly_w, d$w)
      p <- pairwise[pairwise$measure == m & pairwise$outlier_rule == rule, ]
      same(paste(what, "pairwise t"), p$t, d$pw$t.ratio)
      same(paste(what, "pairwise p"), p$p_bonferroni, d$pw$p.value)
      same(paste(what, "pairwise estimate"), p$estimate, d$pw$estimate)
    }
  }
  cat("check_report: afex and emmeans agree on", nrow(anova), "ANOVA rows\n")
}

check_ttest <- function() {
  tt <- read.csv(file.path(report, "tables", "ttests.csv"))
  rows <- tt[tt$outlier_rule == FALSE, ]
  if (nrow(rows) < 15) fail("ttests.csv has", nrow(rows), "rows without the rule")
  for (i in seq_len(nrow(rows))) {
    pair <- strsplit(rows$pair[i], "-")[[1]]
    m <- subject_means(rows$measure[i])
    x <- m$value[m$condition == pair[1]][order(m$subject[m$condition == pair[1]])]
    y <- m$value[m$condition == pair[2]][order(m$subject[m$condition == pair[2]])]
    t <- t.test(x, y, paired = TRUE)
    what <- paste(rows$measure[i], rows$pair[i])
    same(paste(what, "t"), rows$t[i], unname(t$statistic))
    same(paste(what, "p"), rows$p[i], t$p.value)
    same(paste(what, "p Bonferroni"), rows$p_bonferroni[i], min(1, 3 * t$p.value))
  }
  cat("check_report: t.test agrees on", nrow(rows), "rows\n")
}

if (mode == "afex") {
  check_anova()
} else if (mode == "afex-trials") {
  check_anova(by_trial = TRUE)
} else if (mode == "ttest") {
  check_ttest()
} else {
  fail("unknown mode", mode)
}
