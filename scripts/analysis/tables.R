# The report's tables in the thesis's layout (Tables 3.1-3.10): numbers to
# the three decimals the thesis prints, p and partial eta squared without
# the leading zero, "(*)" on a pairwise p below kAlpha.

fmt3 <- function(x) {
  s <- ifelse(is.na(x), "", sprintf("%.3f", x))
  s[s == "-0.000"] <- "0.000"
  s
}
fmt_p <- function(x) sub("^0[.]", ".", fmt3(x))
fmt_df <- function(x) ifelse(is.na(x), "", ifelse(abs(x - round(x)) < 1e-9, sprintf("%d", as.integer(round(x))), fmt3(x)))
fmt_star <- function(p) ifelse(is.na(p), "", paste0(fmt_p(p), ifelse(p < kAlpha, "(*)", "")))
# full precision for the CSV files (deterministic: sprintf, not format)
fmt_full <- function(x) ifelse(is.na(x), "", sprintf("%.12g", x))

kStarNote <- "\\* The mean difference is significant at p = .05 level."

anova_table <- function(results, measures) {
  rows <- lapply(measures, function(m) {
    a <- results[[m]]$anova
    if (is.null(a)) return(c(measure_label(m), rep("", 8), results[[m]]$n))
    c(measure_label(m), fmt_df(a$df), fmt_df(a$df_error), fmt3(a$F), fmt_p(a$p), fmt_p(a$pes),
      fmt3(a$mauchly_w), fmt_p(a$mauchly_p), if (a$corrected) fmt3(a$hf_epsilon) else "",
      results[[m]]$n)
  })
  t <- as.data.frame(do.call(rbind, rows), stringsAsFactors = FALSE)
  names(t) <- c("Source", "df", "error df", "F", "p", "partial eta^2", "Mauchly W", "Mauchly p",
                "HF epsilon", "n")
  t
}

pairwise_p_table <- function(results, measures, conditions) {
  pairs <- vapply(condition_pairs(conditions), paste, "", collapse = "-")
  rows <- lapply(measures, function(m) {
    pw <- results[[m]]$pairwise
    if (is.null(pw)) return(c(measure_label(m), rep("", length(pairs))))
    c(measure_label(m), fmt_star(pw$p[match(pairs, pw$pair)]))
  })
  t <- as.data.frame(do.call(rbind, rows), stringsAsFactors = FALSE)
  names(t) <- c("", pairs)
  t
}

pairwise_detail_table <- function(results, measures) {
  rows <- do.call(rbind, lapply(measures, function(m) {
    pw <- results[[m]]$pairwise
    if (is.null(pw)) return(NULL)
    data.frame(measure = measure_label(m), pair = pw$pair, difference = fmt3(pw$estimate),
               SE = fmt3(pw$se), df = fmt_df(pw$df), t = fmt3(pw$t), p = fmt_star(pw$p))
  }))
  rows
}

ttest_table <- function(results, measures) {
  do.call(rbind, lapply(measures, function(m) {
    tt <- results[[m]]$ttest
    if (is.null(tt)) return(NULL)
    data.frame(measure = measure_label(m), pair = tt$pair, difference = fmt3(tt$estimate),
               t = fmt3(tt$t), df = fmt_df(tt$df), p = fmt_star(tt$p),
               `p (Bonferroni)` = fmt_star(tt$p_bonferroni), n = results[[m]]$n, check.names = FALSE)
  }))
}

descriptive_csv <- function(results, measures) {
  do.call(rbind, lapply(measures, function(m) {
    d <- results[[m]]$desc
    data.frame(measure = m, condition = d$condition, n = d$n, mean = fmt_full(d$mean),
               sem = fmt_full(d$sem))
  }))
}

# the machine-readable tables (tables/*.csv), every number at full precision
anova_csv <- function(results, measures, rule) {
  do.call(rbind, lapply(measures, function(m) {
    a <- results[[m]]$anova
    if (is.null(a)) return(NULL)
    data.frame(measure = m, outlier_rule = rule, n = results[[m]]$n, df = fmt_full(a$df),
               df_error = fmt_full(a$df_error), F = fmt_full(a$F), p = fmt_full(a$p),
               pes = fmt_full(a$pes), mauchly_w = fmt_full(a$mauchly_w),
               mauchly_p = fmt_full(a$mauchly_p), hf_epsilon = fmt_full(a$hf_epsilon),
               hf_corrected = a$corrected)
  }))
}

pairwise_csv <- function(results, measures, rule) {
  do.call(rbind, lapply(measures, function(m) {
    pw <- results[[m]]$pairwise
    if (is.null(pw)) return(NULL)
    data.frame(measure = m, outlier_rule = rule, pair = pw$pair, estimate = fmt_full(pw$estimate),
               se = fmt_full(pw$se), df = fmt_full(pw$df), t = fmt_full(pw$t),
               p_bonferroni = fmt_full(pw$p))
  }))
}

ttest_csv <- function(results, measures, rule) {
  do.call(rbind, lapply(measures, function(m) {
    tt <- results[[m]]$ttest
    if (is.null(tt)) return(NULL)
    data.frame(measure = m, outlier_rule = rule, pair = tt$pair, estimate = fmt_full(tt$estimate),
               t = fmt_full(tt$t), df = fmt_full(tt$df), p = fmt_full(tt$p),
               p_bonferroni = fmt_full(tt$p_bonferroni))
  }))
}

outlier_csv <- function(results, measures) {
  do.call(rbind, lapply(measures, function(m) {
    r <- results[[m]]$replaced
    if (is.null(r) || nrow(r) == 0) return(NULL)
    data.frame(measure = m, subject = r$subject, condition = r$condition, value = fmt_full(r$value),
               replacement = fmt_full(r$replacement))
  }))
}

cells_csv <- function(results, measures) {
  do.call(rbind, lapply(measures, function(m) {
    c <- results[[m]]$cells
    if (nrow(c) == 0) return(NULL)
    data.frame(measure = m, subject = c$subject, condition = c$condition, value = fmt_full(c$value))
  }))
}

write_table_csv <- function(t, path) {
  if (is.null(t)) t <- data.frame(none = character(0))
  write.csv(t, path, row.names = FALSE, quote = FALSE, na = "")
}
