# The report's sections: the input, the tests of each thesis group of
# measures (with the outlier rule as the run chose it, then the other way),
# the outliers, the role exchanges' tables and figures, the force felt and
# the questionnaires.

analysis_method <- function(design) if (identical(design, "exp1")) "ttest" else "anova"

# the measures the thesis's outlier rule was applied to: experiment II's 7
# "independent quantitative measurements" (L610), not E_Total or the
# efficiencies; experiment I's analysis has none (§3.3.4); a study of any
# other design: every measure
kExp2OutlierMeasures <- c("completion_time_s", "faults", "e_h_N_u", "e_c_N_u", "w_h_N_u",
                          "w_c_N_u", "w_total_N_u", "e_h_per_s_N_u_per_s", "e_c_per_s_N_u_per_s",
                          "w_h_per_s_N_u_per_s", "w_c_per_s_N_u_per_s",
                          "w_total_per_s_N_u_per_s")
outlier_rule_applies <- function(design, measure) {
  if (identical(design, "exp1")) return(FALSE)
  if (identical(design, "exp2")) return(measure %in% kExp2OutlierMeasures)
  TRUE
}

analyse_all <- function(study, rule) {
  method <- analysis_method(study$design)
  lapply(stats::setNames(study$measures, study$measures), function(m) {
    cells <- cell_means(study$long[study$long$measure == m, ])
    analyse_cells(cells, study$conditions, rule && outlier_rule_applies(study$design, m), method)
  })
}

# the thesis's groups, then one group of the measures no group names
report_groups <- function(study) {
  groups <- list()
  for (g in thesis_groups(study$design)) {
    g$measures <- intersect(g$measures, study$measures)
    if (length(g$measures) > 0) groups[[length(groups) + 1]] <- g
  }
  rest <- setdiff(study$measures, unlist(lapply(groups, `[[`, "measures")))
  if (length(rest) > 0) {
    groups[[length(groups) + 1]] <- list(title = "Measures", table = c("", ""), figure = "", measures = rest)
  }
  groups
}

left_out_warnings <- function(results, what, unit = "subject") {
  out <- character(0)
  for (m in names(results)) {
    d <- results[[m]]$dropped
    if (length(d) == 0) next
    line <- sprintf("%s: %d %s(s) left out of the within-subject tests for lacking a condition: %s",
                    m, length(d), unit, paste(d, collapse = ", "))
    message("hapticboard: warning: ", what, " ", line)
    out <- c(out, line)
  }
  out
}

# subjects that the study's manifest names but that have no row in
# trials.csv (no block of theirs finished a trial): in no test, and said so
subjects_without_rows <- function(input, study) {
  f <- file.path(input, "manifest.json")
  if (!dir.exists(input) || !file.exists(f)) return(character(0))
  m <- tryCatch(jsonlite::fromJSON(f, simplifyVector = FALSE),
                error = function(e) fail_input(f, 0, "", "not a study's manifest (JSON)"))
  named <- vapply(m$participants, function(p) as.character(p$subject), "")
  missing <- setdiff(named, as.character(study$subjects))
  if (length(missing) == 0) return(character(0))
  line <- sprintf("%d subject(s) of the study's manifest have no trial in trials.csv and are in no test: %s",
                  length(missing), paste(missing, collapse = ", "))
  message("hapticboard: warning: ", line)
  line
}

rule_name <- function(rule) if (rule) "with the outlier rule" else "without the outlier rule"

group_test_blocks <- function(g, results, study, rule) {
  cite <- function(k) if (length(g$table) >= k && nzchar(g$table[k])) paste0(" (thesis Table ", g$table[k], ")") else ""
  if (analysis_method(study$design) == "ttest") {
    return(list(block_table(ttest_table(results, g$measures),
                            paste0(g$title, ": paired t-tests, ", rule_name(rule)), kStarNote)))
  }
  list(block_table(anova_table(results, g$measures),
                   paste0(g$title, ": repeated-measures ANOVA, ", rule_name(rule), cite(1)),
                   "df and p are Huynh-Feldt corrected (HF epsilon given) where Mauchly's test rejects sphericity at p < .05."),
       block_table(pairwise_p_table(results, g$measures, study$conditions),
                   paste0(g$title, ": pairwise comparisons, Bonferroni-corrected p-values, ", rule_name(rule), cite(2)),
                   kStarNote),
       block_table(pairwise_detail_table(results, g$measures),
                   paste0(g$title, ": pairwise comparisons in full (emmeans), ", rule_name(rule))))
}

# what the tests take as a case (docs/report.md "Cases")
cases_note <- function(study) {
  if (study$cases == "subject") return("trials averaged per subject x condition before the tests")
  sprintf(paste("each subject x trial number a case (%d cases; `--cases trial`, the unit of the",
                "thesis's SPSS analysis, docs/report.md): the trials of one subject are not",
                "independent, so these p-values are smaller than they should be"),
          length(unique(study$long$subject)))
}

input_blocks <- function(study, path, rule, n_subjects) {
  items <- c(sprintf("input: `%s` (%d rows)", path, study$rows),
             sprintf("design: %s; %d subjects; conditions %s", ifelse(nzchar(study$design), study$design, "not given"),
                     n_subjects, paste(study$conditions, collapse = ", ")),
             if (nzchar(study$phase_note)) study$phase_note,
             cases_note(study),
             sprintf("main tests %s (more than 3 IQR beyond the quartiles of a condition replaced by the grand mean, thesis L608-612); the other way in section \"%s\"",
                     rule_name(rule), "The main tests the other way"),
             if (analysis_method(study$design) == "ttest") "experiment I: paired t-tests (thesis L362)" else
               "one-way repeated-measures ANOVA (afex), Mauchly's test, Huynh-Feldt correction, Bonferroni pairwise (emmeans)",
             sprintf("R %s, afex %s, emmeans %s, ggplot2 %s", getRversion(), packageVersion("afex"),
                     packageVersion("emmeans"), packageVersion("ggplot2")))
  list(block_heading("Input", 2), block_list(items))
}

outlier_blocks <- function(results, study, rule) {
  counts <- vapply(study$measures, function(m) nrow(results[[m]]$replaced), 0L)
  cells <- vapply(study$measures, function(m) nrow(results[[m]]$cells), 0L)
  total <- sum(counts)
  text <- sprintf("The outlier rule replaced %d of %d values (%.1f%%).", total, sum(cells),
                  if (sum(cells) > 0) 100 * total / sum(cells) else 0)
  if (!rule) text <- paste(text, "(Counted for the tests the other way; the main tests keep every value.)")
  t <- data.frame(measure = vapply(study$measures, measure_label, ""), replaced = counts,
                  values = cells, stringsAsFactors = FALSE)
  blocks <- list(block_heading("Outliers", 2), block_text(text),
                 block_table(t, "Values replaced by the outlier rule, per measure"))
  detail <- outlier_csv(results, study$measures)
  if (!is.null(detail)) blocks <- c(blocks, list(block_table(detail, "Replaced values")))
  blocks
}

measure_sections <- function(study, main, other, rule, tmp) {
  blocks <- list()
  for (g in report_groups(study)) {
    blocks <- c(blocks, list(block_heading(g$title, 2)), group_test_blocks(g, main, study, rule))
    fig <- means_figure(main, g, study$conditions, tmp)
    if (!is.null(fig)) blocks <- c(blocks, list(fig))
  }
  blocks <- c(blocks, list(block_heading("The main tests the other way", 2)))
  for (g in report_groups(study)) blocks <- c(blocks, group_test_blocks(g, other, study, !rule))
  blocks
}

write_csv_tables <- function(study, main, other, rule, tmp) {
  dir <- file.path(tmp, "tables")
  if (analysis_method(study$design) == "ttest") {
    write_table_csv(rbind(ttest_csv(main, study$measures, rule), ttest_csv(other, study$measures, !rule)),
                    file.path(dir, "ttests.csv"))
  } else {
    write_table_csv(rbind(anova_csv(main, study$measures, rule), anova_csv(other, study$measures, !rule)),
                    file.path(dir, "anova.csv"))
    write_table_csv(rbind(pairwise_csv(main, study$measures, rule), pairwise_csv(other, study$measures, !rule)),
                    file.path(dir, "pairwise.csv"))
  }
  with_rule <- if (rule) main else other
  write_table_csv(outlier_csv(with_rule, study$measures), file.path(dir, "outliers.csv"))
  write_table_csv(cells_csv(main, study$measures), file.path(dir, "cells.csv"))
  write_table_csv(descriptive_csv(main, study$measures), file.path(dir, "descriptives.csv"))
}

# the role exchanges' tables (where, and the share by trial), then their figures
role_exchange_blocks <- function(study, tables, o, path, tmp) {
  items <- c(exchange_table_blocks(tables), role_figure_blocks(study, o, path, tmp))
  if (length(items) == 0) return(list())
  c(list(block_heading("Role exchange patterns", 2)), items)
}

build_report <- function(study, responses, o, path, tmp) {
  rule <- o$outliers
  main <- analyse_all(study, rule)
  other <- analyse_all(study, !rule)
  unit <- if (study$cases == "trial") "subject:trial" else "subject"
  warnings <- c(subjects_without_rows(o$input, study), left_out_warnings(main, "measure", unit))
  n_subjects <- length(study$subjects)
  blocks <- c(list(block_heading("Analysis report", 1)), input_blocks(study, path, rule, n_subjects))
  left <- if (length(warnings) == 0) "No subject was left out: every subject has every condition in every measure." else
    warnings
  blocks <- c(blocks, list(block_heading("Subjects left out", 2), block_list(left)))
  blocks <- c(blocks, measure_sections(study, main, other, rule, tmp))
  blocks <- c(blocks, outlier_blocks(if (rule) main else other, study, rule))
  tables <- exchange_tables(study)
  blocks <- c(blocks, role_exchange_blocks(study, tables, o, path, tmp), felt_force_blocks(tables),
              pit_clearance_blocks(tables))
  write_csv_tables(study, main, other, rule, tmp)
  write_exchange_csv(tables, file.path(tmp, "tables"))
  if (!is.null(responses)) blocks <- c(blocks, questionnaire_blocks(responses, study, tmp))
  write_markdown(blocks, file.path(tmp, "report.md"))
  write_html(blocks, file.path(tmp, "report.html"), tmp, "hapticboard analysis report")
}
