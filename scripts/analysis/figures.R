# The report's figures (ggplot2, one style throughout): means with SEM bars
# (thesis Figures 3.10, 3.11, 3.20, 3.21, 3.24), role exchanges per subject
# (3.12), time in each state (3.13, 3.23), where the human took and handed
# over control over the level's drawing (3.22), and a trial's force with the
# role state shaded (3.5, from a run's --log).

suppressPackageStartupMessages(library(ggplot2))

# risk: at 150 dpi a 7-inch-wide figure reads at report size; smaller text
# is lost in the HTML page, larger crowds the facets
kFigureDpi <- 150
kFigureWidth_in <- 7
kStateColours <- c("S1" = "#f0f0f0", "S2,4" = "#9ecae1", "S3" = "#3182bd")

report_theme <- function() {
  theme_bw(base_size = 11) +
    theme(legend.position = "bottom", strip.background = element_rect(fill = "#eeeeee"))
}

save_figure <- function(plot, tmp, name, height_in) {
  file <- file.path("figures", paste0(name, ".png"))
  ggsave(file.path(tmp, file), plot, width = kFigureWidth_in, height = height_in, dpi = kFigureDpi,
         device = "png", type = "cairo")
  file
}

slug <- function(text) gsub("[^a-z0-9]+", "_", tolower(text))

means_figure <- function(results, g, conditions, tmp) {
  d <- do.call(rbind, lapply(g$measures, function(m) {
    x <- results[[m]]$desc
    if (is.null(x) || nrow(x) == 0) return(NULL)
    x$measure <- measure_label(m)
    x
  }))
  if (is.null(d) || nrow(d) == 0) return(NULL)
  d$condition <- factor(d$condition, levels = conditions)
  d$measure <- factor(d$measure, levels = unique(d$measure))
  p <- ggplot(d, aes(condition, mean)) + geom_col(fill = "#6baed6", width = 0.6) +
    geom_errorbar(aes(ymin = mean - sem, ymax = mean + sem), width = 0.2, na.rm = TRUE) +
    facet_wrap(~measure, scales = "free_y", ncol = min(3, length(g$measures))) +
    labs(x = "condition", y = "mean (SEM bars)") + report_theme()
  rows <- ceiling(length(g$measures) / 3)
  file <- save_figure(p, tmp, paste0("means_", slug(g$title)), 1 + 2.6 * rows)
  cf <- if (nzchar(g$figure)) paste0(" (thesis Figure ", g$figure, ")") else ""
  block_figure(file, paste0(g$title, ": means per condition with SEM bars", cf))
}

# the main phase's per-trial values of the columns named, with subject,
# condition and trial
trial_values <- function(study, columns) {
  keep <- study$keep
  d <- data.frame(subject = study$raw$subject[keep], condition = study$raw$condition[keep],
                  trial = if (is.null(study$trial)) 1 else as.numeric(study$trial))
  for (c in columns) d[[c]] <- study$values[[c]][keep]
  d
}

subject_levels <- function(s) {
  u <- unique(s)
  n <- suppressWarnings(as.numeric(u))
  if (all(!is.na(n))) u[order(n)] else sort(u)
}

exchange_conditions <- function(d) setdiff(unique(d$condition), c("NG", "EC"))

exchanges_figure <- function(study, tmp) {
  if (!("role_exchanges" %in% names(study$values))) return(NULL)
  d <- trial_values(study, "role_exchanges")
  d <- d[d$condition %in% exchange_conditions(d), ]
  if (nrow(d) == 0) return(NULL)
  m <- aggregate(role_exchanges ~ subject + condition, data = d, FUN = mean)
  m$subject <- factor(m$subject, levels = subject_levels(m$subject))
  p <- ggplot(m, aes(subject, role_exchanges, fill = condition)) +
    geom_col(position = position_dodge(width = 0.8), width = 0.75) +
    scale_fill_brewer(palette = "Set2") +
    labs(x = "subject", y = "role exchanges per trial (mean)") + report_theme()
  block_figure(save_figure(p, tmp, "role_exchanges_per_subject", 4),
               "Role exchanges per trial by subject (thesis Figure 3.12)")
}

# time in S1, S2 + S4 (merged as the thesis does) and S3, per axis
state_times <- function(study) {
  axes <- c("x", "z")
  cols <- unlist(lapply(axes, function(a) sprintf("time_in_state_%s_S%d_s", a, 1:4)))
  if (!all(cols %in% names(study$values))) return(NULL)
  d <- trial_values(study, cols)
  d <- d[d$condition %in% exchange_conditions(d), ]
  if (nrow(d) == 0) return(NULL)
  do.call(rbind, lapply(axes, function(a) {
    s <- function(k) d[[sprintf("time_in_state_%s_S%d_s", a, k)]]
    rbind(data.frame(d[, c("subject", "condition", "trial")], axis = a, state = "S1", time_s = s(1)),
          data.frame(d[, c("subject", "condition", "trial")], axis = a, state = "S2,4", time_s = s(2) + s(4)),
          data.frame(d[, c("subject", "condition", "trial")], axis = a, state = "S3", time_s = s(3)))
  }))
}

# exp2 runs one machine on |F_HIP|: both axes hold the same times, one is shown
state_axes <- function(st, design) if (identical(design, "exp2")) st[st$axis == "x", ] else st

states_by_subject_figure <- function(study, tmp) {
  st <- state_times(study)
  if (is.null(st)) return(NULL)
  st <- state_axes(st, study$design)
  m <- aggregate(time_s ~ subject + condition + axis + state, data = st, FUN = mean)
  m$subject <- factor(m$subject, levels = subject_levels(m$subject))
  m$state <- factor(m$state, levels = names(kStateColours))
  facet <- if (length(unique(m$axis)) > 1) facet_grid(axis ~ condition, labeller = label_both) else
    facet_grid(. ~ condition)
  p <- ggplot(m, aes(subject, time_s, fill = state)) + geom_col(colour = "#555555", linewidth = 0.2) +
    scale_fill_manual(values = kStateColours) + facet +
    labs(x = "subject", y = "time per trial (s, mean)") + report_theme()
  block_figure(save_figure(p, tmp, "time_in_state_per_subject", 4.5),
               "Time in each state per trial by subject, S2 and S4 merged (thesis Figure 3.13)")
}

states_by_trial_figure <- function(study, tmp) {
  st <- state_times(study)
  if (is.null(st)) return(NULL)
  st <- state_axes(st, study$design)
  m <- aggregate(time_s ~ trial + condition + axis + state, data = st, FUN = mean)
  m$state <- factor(m$state, levels = names(kStateColours))
  m$trial <- factor(m$trial, levels = sort(unique(m$trial)))
  facet <- if (length(unique(m$axis)) > 1) facet_grid(axis ~ condition, labeller = label_both) else
    facet_grid(. ~ condition)
  p <- ggplot(m, aes(trial, time_s, fill = state)) +
    geom_col(position = position_dodge(width = 0.85), width = 0.8, colour = "#555555", linewidth = 0.2) +
    scale_fill_manual(values = kStateColours) + facet +
    labs(x = "trial", y = "time in state (s, mean over subjects)") + report_theme()
  block_figure(save_figure(p, tmp, "time_in_state_per_trial", 4.5),
               "Time in each state per trial, mean over subjects (thesis Figure 3.23)")
}

role_figure_blocks <- function(study, o, path, tmp) {
  figs <- list(exchanges_figure(study, tmp), states_by_subject_figure(study, tmp),
               states_by_trial_figure(study, tmp))
  if (dir.exists(o$input)) figs <- c(figs, list(exchange_positions_figure(o$input, study, tmp)))
  if (nzchar(o$log)) figs <- c(figs, list(force_state_figure(o$log, tmp)))
  Filter(Negate(is.null), figs)
}
