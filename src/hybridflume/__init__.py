"""hybridflume: a hybrid numerical wave flume for coastal safety assessment."""

__version__ = "0.1.0"
