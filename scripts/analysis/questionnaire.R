# Questionnaires (thesis Appendix C; docs/questionnaires.md): the
# definitions in assets/questionnaires/, a responses CSV (subject,
# condition, questionnaire, item, answer), scoring into the categories of
# Tables C.1-C.3, and their tests beside the measures.

read_definition_table <- function(dir, file, needed) {
  path <- file.path(dir, file)
  d <- read_csv_text(path)
  require_columns(d, path, needed)
  d
}

# every questionnaire of the folder: its items (scale, bounds, negative) and
# its categories
read_questionnaires <- function(dir) {
  index <- read_definition_table(dir, "index.csv", c("name", "title"))
  scales <- read_definition_table(dir, "scales.csv", c("scale", "min", "max"))
  scales$min <- suppressWarnings(as.numeric(scales$min))
  scales$max <- suppressWarnings(as.numeric(scales$max))
  defs <- lapply(stats::setNames(index$name, index$name), function(name) {
    items <- read_definition_table(dir, paste0(name, ".items.csv"), c("item", "scale", "negative"))
    cats <- read_definition_table(dir, paste0(name, ".categories.csv"), c("category", "item"))
    s <- match(items$scale, scales$scale)
    list(title = index$title[index$name == name],
         items = data.frame(item = items$item, negative = items$negative == "1",
                            min = scales$min[s], max = scales$max[s]),
         categories = data.frame(category = cats$category, item = cats$item))
  })
  defs
}

check_answer <- function(q, item, text, path, line, col) {
  it <- q$items[q$items$item == item, ]
  if (is.na(it$min)) return(NA_real_)  # free text: not scored
  if (!grepl("^[-+]?[0-9]+([.]0*)?$", text)) {
    fail_input(path, line, col, paste("not a whole number:", quoted(text)))
  }
  v <- as.numeric(text)
  if (v < it$min || v > it$max) {
    fail_input(path, line, col, sprintf("%s is outside the scale %g..%g of item %s", text, it$min,
                                        it$max, item))
  }
  v
}

# the responses, checked row by row against the definitions
read_responses <- function(path, qdir) {
  defs <- read_questionnaires(qdir)
  d <- read_csv_text(path)
  cols <- c("subject", "condition", "questionnaire", "item", "answer")
  require_columns(d, path, cols)
  for (c in cols[1:4]) nonempty_column(d, path, c)
  lines <- attr(d, "lines")
  label <- function(name) column_label(name, match(name, names(d)))
  value <- numeric(nrow(d))
  for (i in seq_len(nrow(d))) {
    q <- defs[[d$questionnaire[i]]]
    if (is.null(q)) {
      fail_input(path, lines[i], label("questionnaire"),
                 paste0("no questionnaire ", quoted(d$questionnaire[i]), " (", paste(names(defs), collapse = ", "), ")"))
    }
    if (!(d$item[i] %in% q$items$item)) {
      fail_input(path, lines[i], label("item"),
                 paste0("no item ", quoted(d$item[i]), " in questionnaire ", d$questionnaire[i]))
    }
    value[i] <- check_answer(q, d$item[i], d$answer[i], path, lines[i], label("answer"))
  }
  key <- paste(d$subject, d$condition, d$questionnaire, d$item, sep = "\r")
  dup <- which(duplicated(key))
  if (length(dup) > 0) fail_input(path, lines[dup[1]], "", "a second answer to the same item by the same subject under the same condition")
  list(path = path, defs = defs,
       answers = data.frame(subject = d$subject, condition = d$condition, questionnaire = d$questionnaire,
                            item = d$item, answer = value))
}

# Item scores on the answer's own scale: an affirmative item scores its
# answer, a negative one (min + max) - answer: 8 - val on a 7-point scale.
# The thesis (L2144, L2249) scores val - 1 and 7 - val, i.e. 0..6: the same
# scores less 1, which changes no test (docs/questionnaires.md).
item_scores <- function(answers, q) {
  it <- q$items[match(answers$item, q$items$item), ]
  ifelse(it$negative, it$min + it$max - answers$answer, answers$answer)
}

# a category's score per subject x condition: the mean of its items' scores,
# missing when any of its items is unanswered
score_questionnaire <- function(answers, q) {
  answers <- answers[!is.na(answers$answer), ]
  answers$score <- item_scores(answers, q)
  out <- list()
  for (cat in unique(q$categories$category)) {
    items <- q$categories$item[q$categories$category == cat]
    a <- answers[answers$item %in% items, ]
    if (nrow(a) == 0) next
    for (key in unique(paste(a$subject, a$condition, sep = "\r"))) {
      rows <- a[paste(a$subject, a$condition, sep = "\r") == key, ]
      s <- if (all(items %in% rows$item)) mean(rows$score) else NA_real_
      out[[length(out) + 1]] <- data.frame(subject = rows$subject[1], condition = rows$condition[1],
                                           category = cat, value = s)
    }
  }
  do.call(rbind, out)
}

score_all <- function(responses) {
  do.call(rbind, lapply(unique(responses$answers$questionnaire), function(name) {
    s <- score_questionnaire(responses$answers[responses$answers$questionnaire == name, ],
                             responses$defs[[name]])
    if (is.null(s)) return(NULL)
    cbind(questionnaire = name, s)
  }))
}

questionnaire_results <- function(scores, name, conditions, method) {
  s <- scores[scores$questionnaire == name, ]
  cats <- unique(s$category)
  lapply(stats::setNames(cats, cats), function(cat) {
    cells <- s[s$category == cat & !is.na(s$value), c("subject", "condition", "value")]
    r <- analyse_cells(cells, conditions, rule = FALSE, method = method)
    if (r$n >= 2) r$nonparametric <- nonparametric_rows(r$cells, conditions)
    r
  })
}

nonparametric_table <- function(results, conditions) {
  pairs <- vapply(condition_pairs(conditions), paste, "", collapse = "-")
  rows <- lapply(names(results), function(cat) {
    np <- results[[cat]]$nonparametric
    if (is.null(np)) return(c(cat, rep("", 3 + length(pairs))))
    fr <- np$friedman
    c(cat, if (is.null(fr)) c("", "", "") else c(fmt3(fr$chi2), fmt_df(fr$df), fmt_p(fr$p)),
      fmt_star(np$pairwise$p_bonferroni[match(pairs, np$pairwise$pair)]))
  })
  t <- as.data.frame(do.call(rbind, rows), stringsAsFactors = FALSE)
  names(t) <- c("", "Friedman chi^2", "df", "p", paste("Wilcoxon", pairs))
  t
}

questionnaire_tables <- function(results, name, title, conditions, method) {
  cats <- names(results)
  lbl <- function(t) {
    t[[1]] <- cats
    t
  }
  blocks <- if (method == "ttest") {
    list(block_table(ttest_table(results, cats), paste0(title, ": paired t-tests"), kStarNote))
  } else {
    list(block_table(lbl(anova_table(results, cats)), paste0(title, ": repeated-measures ANOVA (cf. thesis Table 3.9)")),
         block_table(lbl(pairwise_p_table(results, cats, conditions)),
                     paste0(title, ": pairwise comparisons, Bonferroni-corrected p-values (cf. thesis Table 3.10)"), kStarNote))
  }
  c(blocks, list(block_table(nonparametric_table(results, conditions),
                             paste0(title, ": Friedman test and Wilcoxon signed-rank tests, Bonferroni-corrected"),
                             kStarNote)))
}

questionnaire_blocks <- function(responses, study, tmp) {
  scores <- score_all(responses)
  write_table_csv(data.frame(questionnaire = scores$questionnaire, subject = scores$subject,
                             condition = scores$condition, category = scores$category,
                             score = fmt_full(scores$value)),
                  file.path(tmp, "tables", "questionnaire_scores.csv"))
  blocks <- list(block_heading("Questionnaires", 2),
                 block_text(sprintf("Responses: `%s`. Category scores on the answers' scale (a negative item scores min + max - answer, 8 - answer on 7 points); no outlier rule.", responses$path)))
  method <- analysis_method(study$design)
  desc <- list()
  for (name in unique(scores$questionnaire)) {
    conditions <- order_conditions(unique(scores$condition[scores$questionnaire == name]))
    res <- questionnaire_results(scores, name, conditions, method)
    title <- responses$defs[[name]]$title
    desc[[name]] <- cbind(questionnaire = name, descriptive_csv(res, names(res)))
    left <- left_out_warnings(res, paste("questionnaire", name))
    blocks <- c(blocks, list(block_heading(title, 3)))
    if (length(left) > 0) blocks <- c(blocks, list(block_text("Subjects left out:"), block_list(left)))
    blocks <- c(blocks, questionnaire_tables(res, name, title, conditions, method))
    g <- list(title = paste("questionnaire", name), figure = if (name == "exp2") "3.25" else if (name == "exp1") "3.6-3.9" else "",
              measures = names(res))
    fig <- means_figure(res, g, conditions, tmp)
    if (!is.null(fig)) blocks <- c(blocks, list(fig))
  }
  write_table_csv(do.call(rbind, desc), file.path(tmp, "tables", "questionnaire_descriptives.csv"))
  blocks
}
