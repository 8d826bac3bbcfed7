"""Matplotlib figures for results and studies (Agg backend, PNG files); one module per topic.

matplotlib is imported inside the figure functions only, so importing symmoor stays light.
"""
