# The report's statistics. Every test statistic comes from R's libraries:
# afex (aov_ez) for the repeated-measures ANOVA, its Mauchly test and the
# Huynh-Feldt correction; emmeans for the Bonferroni pairwise comparisons;
# R's stats for the paired t-tests, Friedman and Wilcoxon signed-rank tests.
# What is computed here is only bookkeeping: means, the outlier rule's
# hinges, and which rows enter a test (docs/report.md).

# thesis §3.4.6 (L610): more than 3 interquartile ranges beyond a quartile
kOutlierIqr <- 3
# thesis L610-612 and L621: the tests' level
kAlpha <- 0.05

# the cells of one measure: one value per subject x condition, the mean of
# that subject's trials under the condition (missing trial values left out)
cell_means <- function(long) {
  ok <- !is.na(long$value)
  if (!any(ok)) return(data.frame(subject = character(0), condition = character(0), value = numeric(0)))
  m <- aggregate(value ~ subject + condition, data = long[ok, ], FUN = mean)
  m[order(m$subject, m$condition), ]
}

# subjects without a value under every condition are left out of that
# measure's within-subject tests (the report names them)
complete_subjects <- function(cells, conditions) {
  counts <- table(factor(cells$subject, levels = unique(cells$subject)))
  have <- tapply(cells$condition, cells$subject, function(cs) all(conditions %in% cs))
  keep <- names(have)[have]
  list(cells = cells[cells$subject %in% keep, ], dropped = setdiff(names(counts), keep))
}

# The outlier rule (docs/report.md): per condition, the hinges (Tukey's, as
# SPSS's boxplots draw them: R's fivenum) of the subjects' values; a value
# more than 3 hinge spreads below the lower or above the upper hinge is an
# outlier; each outlier is replaced by the grand mean of the measure, the
# mean over all conditions of the values that are not outliers.
outlier_rule <- function(cells) {
  flag <- rep(FALSE, nrow(cells))
  for (cond in unique(cells$condition)) {
    i <- which(cells$condition == cond)
    h <- fivenum(cells$value[i])
    spread <- h[4] - h[2]
    flag[i] <- cells$value[i] < h[2] - kOutlierIqr * spread |
      cells$value[i] > h[4] + kOutlierIqr * spread
  }
  replacement <- if (any(!flag)) mean(cells$value[!flag]) else NA_real_
  replaced <- cells[flag, ]
  replaced$replacement <- rep(replacement, nrow(replaced))
  cells$value[flag] <- replacement
  list(cells = cells, replaced = replaced)
}

as_test_frame <- function(cells, conditions) {
  data.frame(subject = factor(cells$subject),
             condition = factor(cells$condition, levels = conditions),
             value = cells$value)
}

# afex's one-way repeated-measures ANOVA of the cells' value
fit_anova <- function(cells, conditions) {
  d <- as_test_frame(cells, conditions)
  suppressMessages(suppressWarnings(
    afex::aov_ez(id = "subject", dv = "value", data = d, within = "condition",
                 anova_table = list(es = "pes", correction = "none"))))
}

# one row: df, error df, F, p and partial eta squared, uncorrected and, when
# Mauchly's test rejects sphericity at kAlpha, Huynh-Feldt corrected
anova_row <- function(fit) {
  plain <- suppressWarnings(anova(fit, es = "pes", correction = "none"))
  hf <- suppressWarnings(anova(fit, es = "pes", correction = "HF"))
  sph <- suppressWarnings(summary(fit))$sphericity.tests
  has_test <- !is.null(sph) && length(sph) > 0 && nrow(sph) > 0
  w <- if (has_test) sph[1, "Test statistic"] else NA_real_
  w_p <- if (has_test) sph[1, "p-value"] else NA_real_
  eps <- if (has_test) hf[1, "num Df"] / plain[1, "num Df"] else NA_real_
  corrected <- has_test && !is.na(w_p) && w_p < kAlpha
  use <- if (corrected) hf else plain
  data.frame(df = use[1, "num Df"], df_error = use[1, "den Df"], F = use[1, "F"],
             p = use[1, "Pr(>F)"], pes = use[1, "pes"], mauchly_w = w, mauchly_p = w_p,
             hf_epsilon = eps, corrected = corrected, check.names = FALSE)
}

# emmeans's Bonferroni-corrected pairwise comparisons of the conditions, on
# afex's multivariate model (named, not left to afex's default): each pair's
# paired t-test
pairwise_rows <- function(fit) {
  em <- suppressMessages(emmeans::emmeans(fit, ~condition, model = "multivariate"))
  s <- as.data.frame(summary(pairs(em, adjust = "bonferroni")))
  data.frame(pair = gsub(" ", "", as.character(s$contrast)), estimate = s$estimate, se = s$SE,
             df = s$df, t = s$t.ratio, p = s$p.value)
}

condition_pairs <- function(conditions) {
  combos <- utils::combn(conditions, 2)
  lapply(seq_len(ncol(combos)), function(k) combos[, k])
}

# cells in wide form: one row per subject, one column per condition
wide_cells <- function(cells, conditions) {
  subjects <- sort(unique(cells$subject))
  sapply(conditions, function(cond) {
    v <- cells[cells$condition == cond, ]
    v$value[match(subjects, v$subject)]
  })
}

# experiment I (thesis L362): paired t-tests between each pair of
# conditions; p as the t-test gives it and Bonferroni-corrected
paired_t_rows <- function(cells, conditions) {
  w <- wide_cells(cells, conditions)
  pairs <- condition_pairs(conditions)
  rows <- lapply(pairs, function(p) {
    t <- stats::t.test(w[, p[1]], w[, p[2]], paired = TRUE)
    data.frame(pair = paste0(p[1], "-", p[2]), estimate = unname(t$estimate),
               t = unname(t$statistic), df = unname(t$parameter), p = t$p.value)
  })
  out <- do.call(rbind, rows)
  out$p_bonferroni <- pmin(1, out$p * length(pairs))
  out
}

# Likert scores (questionnaires): Friedman's test over the conditions, and
# Wilcoxon signed-rank tests between each pair, Bonferroni-corrected; the
# normal approximation with continuity correction throughout, since ties
# are the rule on a 7-point scale and the exact test refuses them
nonparametric_rows <- function(cells, conditions) {
  w <- wide_cells(cells, conditions)
  fr <- if (length(conditions) > 2) stats::friedman.test(w) else NULL
  pairs <- condition_pairs(conditions)
  rows <- lapply(pairs, function(p) {
    x <- suppressWarnings(stats::wilcox.test(w[, p[1]], w[, p[2]], paired = TRUE, exact = FALSE,
                                             correct = TRUE))
    data.frame(pair = paste0(p[1], "-", p[2]), V = unname(x$statistic), p = x$p.value)
  })
  pw <- do.call(rbind, rows)
  pw$p_bonferroni <- pmin(1, pw$p * length(pairs))
  list(friedman = if (is.null(fr)) NULL else
         data.frame(chi2 = unname(fr$statistic), df = unname(fr$parameter), p = fr$p.value),
       pairwise = pw)
}

descriptives <- function(cells, conditions) {
  do.call(rbind, lapply(conditions, function(cond) {
    v <- cells$value[cells$condition == cond]
    data.frame(condition = cond, n = length(v), mean = mean(v),
               sem = if (length(v) > 1) stats::sd(v) / sqrt(length(v)) else NA_real_)
  }))
}

# one measure's whole analysis: cells -> complete subjects -> outliers (when
# `rule`) -> tests
analyse_cells <- function(cells, conditions, rule, method) {
  comp <- complete_subjects(cells, conditions)
  used <- comp$cells
  replaced <- used[0, ]
  if (rule && nrow(used) > 0) {
    o <- outlier_rule(used)
    used <- o$cells
    replaced <- o$replaced
  }
  res <- list(cells = used, dropped = comp$dropped, replaced = replaced,
              n = length(unique(used$subject)), desc = descriptives(used, conditions))
  if (res$n < 2) return(res)
  if (method == "anova") {
    fit <- fit_anova(used, conditions)
    res$anova <- anova_row(fit)
    res$pairwise <- pairwise_rows(fit)
  } else {
    res$ttest <- paired_t_rows(used, conditions)
  }
  res
}
